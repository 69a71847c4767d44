note: "chosen by the ensemble protocol: C1-ANN-3 (stacking F0.5 0.847 ± 0.085 on the ensemble-training split)"
members:
  - T0-COV-75-ADA-REAL-2
  - T1-COV-75-SVM-RBF
  - T2-COV-75-ADA-REAL-2
hidden_layers: 3
folds: 10
min_precision: 0.995
seed: 1
