#pragma once
// The decision on each detected candidate: the ensemble's answer on its shadow image, then the
// handle-geometry check (perception/handle_geometry.h) on its measured extents, then the door
// context (a door edge near it; one handle per door). What `run`, `detect --model` and the tests
// use, so they decide alike.
#include <filesystem>
#include <vector>

#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/perception/door_opening.h"

namespace doorsim::scenarios {

/// `params` with the images `model` classifies on made too: the height image for a model whose
/// members read it (DetectorParams::height_image). What `run`, `detect` and `evaluate` detect with.
perception::DetectorParams detector_params_for(const ensemble::StackedEnsemble& model, perception::DetectorParams params);

/// Candidates outside the operating envelope are not classified: their decision is type 0, not
/// accepted, with Decision::out_of_envelope set. With `opening` (the map's door opening), the
/// door-opening check too.
std::vector<ensemble::Decision> classify_candidates(const ensemble::StackedEnsemble& model,
                                                    const perception::Detection& detection,
                                                    const perception::DetectorParams& params,
                                                    const perception::DoorOpening* opening = nullptr);

/// The geometry check alone, on decisions already made: an accepted Type 1/2 answer for a
/// candidate without a handle's size becomes "unsure", with the reason in Decision::veto.
void apply_handle_geometry(const perception::Detection& detection, const perception::DetectorParams& params,
                           std::vector<ensemble::Decision>& decisions);

/// The door-context check (DetectorParams::require_door_edge), on decisions already made: an
/// accepted Type 1/2 answer for a candidate with no door edge found within
/// side_max_edge_distance_m (Candidate::side unknown) becomes "unsure", Decision::door_context set.
void apply_door_edge(const perception::Detection& detection, const perception::DetectorParams& params,
                     std::vector<ensemble::Decision>& decisions);

/// The door-opening check (DetectorParams::door_opening_gate), on decisions already made: an
/// accepted Type 1/2 answer whose grasp point lies more than door_opening_tolerance_m beyond the
/// map's door opening becomes "unsure", Decision::door_context set.
void apply_door_opening(const perception::Detection& detection, const perception::DetectorParams& params,
                        const perception::DoorOpening& opening, std::vector<ensemble::Decision>& decisions);

/// One handle per door face (DetectorParams::one_handle_per_door), on decisions already made: of
/// the accepted Type 1/2 answers on one plane, the one nearest its door edge stays accepted (ties:
/// the larger margin); the others become "unsure", Decision::door_context set.
void apply_one_handle_per_door(const perception::Detection& detection, const perception::DetectorParams& params,
                               std::vector<ensemble::Decision>& decisions);

/// The operating envelope: a candidate the detector marked out of envelope is never accepted,
/// whatever its answer (Decision::out_of_envelope carries the reason).
void apply_operating_envelope(const perception::Detection& detection, std::vector<ensemble::Decision>& decisions);

/// The same checks on a dataset candidate's recorded geometry, for choosing the ensemble's safety
/// margins and evaluating its operating point as the pipeline runs: the handle-geometry check on
/// the manifest's extents, and the door-context check (a door edge within
/// door_edge_max_distance_m) where the manifest records the edge distance (since session 10), and
/// the door-opening check where it records the distance beyond the opening (since session 17).
ensemble::HandleVeto handle_geometry_veto(const perception::DetectorParams& params);

/// handle_geometry_veto with the detector a dataset's candidates came from (its detector.yaml, or
/// the defaults: dataset_detector_params): what `ensemble` and `train --ensemble` apply.
ensemble::HandleVeto dataset_geometry_veto(const std::filesystem::path& dataset);

}  // namespace doorsim::scenarios
