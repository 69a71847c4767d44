# The protocol's choice on the session-4 catalogue dataset (scenarios/datasets/catalogue.yaml now);
# session 9's run on the generated dataset is ensemble.yaml.
note: "chosen by the ensemble protocol: C1-ANN-1 (stacking F0.5 0.940 ± 0.040 on the ensemble-training split)"
members:
  - T0-COV-75-KNN-3
  - T1-COV-75-SVM-RBF
  - T2-COV-75-SVM-LIN
hidden_layers: 1
folds: 10
min_precision: 0.995
seed: 1
