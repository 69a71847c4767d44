# The default ensemble (`doorsim ensemble` builds it from the default dataset; `doorsim run`,
# `doorsim classify` and `doorsim detect --model default` use it). This is the configuration the
# ensemble protocol chose (`doorsim train --data DIR --grid FILE --ensemble`) on the default
# dataset with the grid HOG/COV × PCA-75 × KNN-3/SVM-RBF/RT-19/ADA-REAL-2: per type, the
# equivalent classifier (Tukey's HSD) with the smallest footprint, then C-1 stacked by an MLP with
# one hidden layer (the stacking candidates equivalent to the best with the fewest members).
# docs/ENSEMBLE.md compares it with the protocol's pick from a larger grid and with a HOG + COV set.
note: "chosen by the ensemble protocol: C1-ANN-1 (docs/ENSEMBLE.md)"
members:
  - T0-COV-75-ADA-REAL-2
  - T1-COV-75-SVM-RBF
  - T2-COV-75-ADA-REAL-2
hidden_layers: 1
folds: 10
min_precision: 0.995
seed: 2014
