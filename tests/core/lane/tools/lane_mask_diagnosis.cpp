// Diagnosis for issue 6 (not a test): runs the lane tracker over a synthetic drive with the ground truth's
// vehicle boxes, once with rectangle boxes and once with the ground-contact mask, and prints the candidates
// in the boxes' corner triangles (how many lie on true paint) and the MAE per boundary and distance.
//
//   lane_mask_diagnosis DRIVE_DIR [VEHICLE_WIDTH_M] [MIN_VISIBLE]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "surround/drive/drive.hpp"
#include "surround/lane/synthetic_evaluation.hpp"

using namespace surround;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lane_mask_diagnosis DRIVE_DIR [VEHICLE_WIDTH_M] [MIN_VISIBLE]\n");
    return 2;
  }
  auto drive = drive::read_drive(argv[1]);
  if (!drive.ok()) {
    std::fprintf(stderr, "%s\n", drive.status().message().c_str());
    return 1;
  }
  lane::SyntheticEvaluationOptions options;
  options.mask_vehicles = lane::VehicleMasking::kTruth;
  options.min_visible_fraction = argc > 3 ? std::atof(argv[3]) : 0.0;
  for (int contact = 0; contact < 2; ++contact) {
    lane::LaneParams params;
    params.vehicle_mask.ground_contact = contact == 1;
    if (argc > 2) params.vehicle_mask.vehicle_width = std::atof(argv[2]);
    auto eval = lane::evaluate_synthetic_drive(*drive, params, std::nullopt, options);
    if (!eval.ok()) {
      std::fprintf(stderr, "%s\n", eval.status().message().c_str());
      return 1;
    }
    std::printf("%s (vehicle_width %.2f m): %lld candidates, %lld removed, %lld in corner triangles, %lld of them "
                "within %.2f m of a true boundary\n",
                contact ? "ground contact" : "rectangle", params.vehicle_mask.vehicle_width,
                static_cast<long long>(eval->candidates), static_cast<long long>(eval->candidates_on_vehicles),
                static_cast<long long>(eval->candidates_beside_vehicles),
                static_cast<long long>(eval->beside_vehicles_on_paint), lane::SyntheticEvaluation::kPaintTolerance);
    for (const lane::BoundaryEvaluation& b : eval->boundaries) {
      std::printf("  boundary %+d: detected %.3f, MAE", static_cast<int>(b.position), b.detected_share());
      for (std::size_t i = 0; i < lane::kEvaluationDistances.size(); ++i) {
        std::printf(" %.0fm %.2f cm", lane::kEvaluationDistances[i], 100.0 * b.at[i].mean_abs_error);
      }
      std::printf("\n");
    }
  }
  return 0;
}
