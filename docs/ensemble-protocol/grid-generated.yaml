# The protocol's grid on the generated default dataset (session 9). The session-2 grid (grid.yaml:
# COV/HOG × PCA 75/85 × 7 classifiers, 84 jobs) would take about 5 h on this machine's two cores
# at this dataset's 10,744 training images (its first 16 jobs took 1,400 core-seconds for the
# cheapest feature alone). Kept: PCA 75 (the 85s were never significantly better in any earlier
# selection and cost up to twice as much), KNN-3 (KNN-7 scored within 0.002 of it on COV-75
# Type 0), SVM-LIN, SVM-RBF and ADA-REAL-2. Dropped: RT-19 and ADA-DSC-2, the two lowest on COV
# for Types 0 and 1 in that partial run (0.949/0.952 against SVM-RBF's 0.970; 0.774/0.804
# against 0.907) and the two slowest.
features: [COV, HOG]
pca: [0.75]
classifiers: [KNN-3, SVM-LIN, SVM-RBF, ADA-REAL-2]
