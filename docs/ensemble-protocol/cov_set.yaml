# The default ensemble until session 3 (docs/ENSEMBLE.md compares it): the ensemble protocol's
# choice from the grid HOG/COV × PCA-75 × KNN-3/SVM-RBF/RT-19/ADA-REAL-2 on the default dataset of
# then — per type the equivalent classifier (Tukey's HSD) with the smallest footprint, C-1 stacked
# by an MLP with one hidden layer. Build it with
# `doorsim ensemble --config docs/ensemble-protocol/cov_set.yaml --out FILE`.
note: "COV-75 ADA-REAL-2 / SVM-RBF / ADA-REAL-2, the protocol's footprint pick (docs/ENSEMBLE.md)"
members:
  - T0-COV-75-ADA-REAL-2
  - T1-COV-75-SVM-RBF
  - T2-COV-75-ADA-REAL-2
hidden_layers: 1
folds: 10
min_precision: 0.995
seed: 2014
