features: [COV, HOG]
pca: [0.75, 0.85]
classifiers: [KNN-3, KNN-7, SVM-LIN, SVM-RBF, RT-19, ADA-REAL-2, ADA-DSC-2]
