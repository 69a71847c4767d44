# The protocol's grid on the generated default dataset (session 9): COV × PCA 75/85 × KNN-3/7,
# SVM-LIN, SVM-RBF, ADA-REAL-2 × 3 types × 10 folds by scene variant.
# Why not the session-2 grid (grid.yaml: COV and HOG × PCA 75/85 × 7 classifiers): on this
# dataset's 10,744 training images the HOG half cannot run on this machine's two cores in a
# session. One HOG PCA fit per fold (8,100 values, ~9,700 rows, cv::PCA on the reference BLAS)
# is the bottleneck: a first attempt ran 38 CPU-minutes after the COV part without finishing one
# HOG job. Dropped as well: RT-19 and ADA-DSC-2, the two lowest COV scores for Types 0 and 1 in
# that attempt (0.949 / 0.952 against SVM-RBF's 0.970; 0.774 / 0.804 against 0.907) and the
# two slowest COV learners (133–197 s and 91–157 s per configuration against KNN's 14–30 s).
features: [COV]
pca: [0.75, 0.85]
classifiers: [KNN-3, KNN-7, SVM-LIN, SVM-RBF, ADA-REAL-2]
