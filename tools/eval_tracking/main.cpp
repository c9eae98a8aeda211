// surround-eval-tracking: CLEAR-MOT accuracy of a results file against its synthetic drive.
#include <fstream>
#include <iostream>

#include "cli_args.hpp"
#include "results_io.hpp"
#include "track_evaluation.hpp"

int main(int argc, char** argv) {
  using namespace surround;
  auto args = cli::Args::parse(argc, argv, {{"results"}, {"drive"}, {"out"}, {"max-range"}, {"gate"}, {"help", false}});
  if (!args.ok()) {
    std::cerr << "surround-eval-tracking: " << args.status().message() << "\n";
    return 2;
  }
  if (args->has("help")) {
    std::cout << "usage: surround-eval-tracking --results FILE.jsonl --drive DIR [--out FILE.json] [--max-range M (50)] "
                 "[--gate M (2)]\n\nScores the tracks (position RMSE, MOTA, MOTP, identity switches, recall, precision) "
                 "against the drive's ground truth.\n";
    return 0;
  }
  auto results_path = args->require("results");
  auto drive_dir = args->require("drive");
  client::TrackEvaluationParams params;
  auto range = args->number_or("max-range", params.max_range, 1.0, 1000.0);
  auto gate = args->number_or("gate", params.match_gate, 0.1, 20.0);
  for (const Status& s : {results_path.status(), drive_dir.status(), range.status(), gate.status()}) {
    if (!s.ok()) {
      std::cerr << "surround-eval-tracking: " << s.message() << "\n";
      return 2;
    }
  }
  params.max_range = *range;
  params.match_gate = *gate;
  auto drive = drive::read_drive(*drive_dir);
  if (!drive.ok()) {
    std::cerr << "surround-eval-tracking: " << drive.status().message() << "\n";
    return 1;
  }
  auto results = client::read_results_jsonl(*results_path);
  if (!results.ok()) {
    std::cerr << "surround-eval-tracking: " << results.status().message() << "\n";
    return 1;
  }
  auto metrics = client::evaluate_tracks(*results, *drive, params);
  if (!metrics.ok()) {
    std::cerr << "surround-eval-tracking: " << metrics.status().message() << "\n";
    return 1;
  }
  const std::string json = client::metrics_to_json(*metrics, params, results->size());
  if (auto out = args->get("out")) {
    std::ofstream f(*out);
    if (!f) {
      std::cerr << "surround-eval-tracking: cannot write '" << *out << "'\n";
      return 1;
    }
    f << json << "\n";
  }
  std::printf("tracking vs ground truth (within %.0f m): position RMSE %.3f m, MOTA %.3f, MOTP %.3f m, recall %.3f, "
              "precision %.3f, %d identity switches, %d fragmentations\n",
              params.max_range, metrics->position_rmse, metrics->mota, metrics->motp, metrics->recall,
              metrics->precision, metrics->identity_switches, metrics->fragmentations);
  return 0;
}
