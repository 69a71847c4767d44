# The default ensemble (`doorsim ensemble` builds it from the default dataset; `doorsim run`,
# `doorsim classify` and `doorsim detect --model default` use it).
#
# Trained since session 8 on the generated default dataset (scenarios/datasets/default.yaml); the
# configuration was chosen on the catalogue's data and not yet re-chosen by the protocol on the
# generated one (its grid over 14,500 images does not fit a session on two cores).
#
# Where it comes from (docs/ENSEMBLE.md, docs/ensemble-protocol/): the ensemble protocol
# (`doorsim train --data out/datasets/default --grid docs/ensemble-protocol/grid.yaml --ensemble`)
# found every one of each type's ten best configurations equivalent by Tukey's HSD and, for the
# smallest footprint, chose COV-75 KNN-3 / SVM-RBF / SVM-LIN stacked by an MLP with one hidden
# layer (docs/ensemble-protocol/ensemble.yaml). This set holds, per type, two of the equivalent
# ones: HOG-75-SVM-LIN (ranks 1/4/3, one PCA shared by the three types) and COV-75-SVM-RBF (the
# protocol's Type 1 choice), stacked by the protocol's MLP with one hidden layer. It was picked by
# hand among the equivalent configurations, by measurement on the safety suite, which the test
# split does not measure: session 4, 0 false-positive views and recall 0.940 against the footprint
# pick's 2 (reflective deadbolts taken for knobs) and 0.918, though the footprint pick scores
# higher on the test split (F0.5 0.992 against 0.984), for 10 MB more (docs/ENSEMBLE.md).
#
# Since session 20 the margins depend on the candidate's kind where val shows they must
# (`kind_margins: significant`): a kind whose answers at the type's margin are significantly less
# precise than asked gets its own, higher margin (Type 1's reflective holes: card readers and
# deadbolts). Chosen on dev and dev2 over seeds 2014 and 2015: 22 false-positive views of 10,400
# against 35, 3,488 handles against 3,598 (docs/ENSEMBLE.md, "Session 20").
#
# Since session 22 the margins leave out what one handle per door vetoes in a run
# (`one_handle_margins`): a Type 1/2 answer on a door where another, nearer its edge, claims the
# door. On the default dataset the margins come out the same with seeds 2014 and 2015 (no such
# answer set them); the test split's operating point applies the check too.
# Since session 26 the members also train on each Type 1/2 training image mirrored left to right
# (`mirror_handles`): a door of the other hand, seen from the mirrored approach. Chosen on dev, dev2
# and dev3 over seeds 2014 and 2015: 84 false-positive views of 16,800 against 68, 6,009 handles
# against 5,472; with seed 2014 (this file's) 35 against 36 and 2,874 against 2,728
# (docs/ENSEMBLE.md, "Session 26").
# Since session 28 the dataset's val split, which sets the margins, holds the knob-sized look-alikes
# near the handle (scenes/generators/knob_negatives.yaml) and the detector takes knobs from 2.5 cm
# across. Chosen on dev, dev2 and dev3 over seeds 2014 and 2015 by the operating point's own promise:
# the only configuration measured whose accepted answers keep precision 0.995 on doors val never saw
# (0.9953 / 0.9954, against the session-27 default's 0.9886 / 0.9855): 19 false-positive views of
# 16,800 against 79, 4,052 handles against 5,978 (docs/ENSEMBLE.md, "Session 28").
# Since session 32 the stacking MLP also takes each candidate's kind and size (`size_inputs`: hole
# or solid, width, height and depth in tenths of a metre), and its cross-fitting is repeated on five
# partitions of val (`repeats: 5`; 50 MLPs shipped, their outputs averaged). With one partition the
# sizes make the argmax better but the margins fall with one fold draw (session 20); five partitions
# hold them. Chosen on dev, dev2 and dev3 over seeds 2014 and 2015, stacking only (the members are
# the same): 16 false-positive views of 16,800 against 15, 4,635 handles against 4,052, precision
# 0.9963 / 0.9969 (docs/ENSEMBLE.md, "Session 32").
note: "HOG-75-SVM-LIN + COV-75-SVM-RBF per type, among the protocol's equivalent configurations (docs/ENSEMBLE.md)"
members:
  - T0-HOG-75-SVM-LIN
  - T1-HOG-75-SVM-LIN
  - T2-HOG-75-SVM-LIN
  - T0-COV-75-SVM-RBF
  - T1-COV-75-SVM-RBF
  - T2-COV-75-SVM-RBF
hidden_layers: 1
folds: 10
min_precision: 0.995
seed: 2014
kind_margins: significant
one_handle_margins: true
mirror_handles: true
size_inputs: true
repeats: 5
