// surround-al end to end: --quick on the real data (skips without SURROUND_DATA, default
// ../shared/data) writes every row, the tables and readable plots; bad flags are one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "support/real_data.hpp"

namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return surround::test_support::real_data_dir(); }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

#ifdef SURROUND_AL_BIN
// Runs surround-al with `args`; returns the exit code, stderr in *err.
int run_al(const std::string& args, const fs::path& dir, std::string* err) {
  const fs::path err_file = dir / "stderr.txt";
  const std::string cmd = std::string(SURROUND_AL_BIN) + " " + args + " > " + (dir / "stdout.txt").string() + " 2> " +
                          err_file.string();
  const int status = std::system(cmd.c_str());
  *err = read(err_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("surround_al_tool_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(SurroundAl, BadFlagsAreOneLineErrorsNamingTheFlag) {
  const fs::path dir = fresh_dir("flags");
  std::string err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --sizes 100,x", dir, &err), 2);
  EXPECT_NE(err.find("--sizes"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --epsilon 0.7", dir, &err), 2);
  EXPECT_NE(err.find("--epsilon"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --families svm", dir, &err), 2);
  EXPECT_NE(err.find("--families"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --clip-frames maybe", dir, &err), 2);
  EXPECT_NE(err.find("--clip-frames must be on or off"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --clip-gap 0", dir, &err), 2);
  EXPECT_NE(err.find("--clip-gap"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --surplus best", dir, &err), 2);
  EXPECT_NE(err.find("--surplus"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --review-score 2", dir, &err), 2);
  EXPECT_NE(err.find("--review-score"), std::string::npos) << err;
  EXPECT_EQ(run_al("--out " + (dir / "o").string() + " --clip-part-negatives 1", dir, &err), 2);
  EXPECT_NE(err.find("--clip-part-negatives"), std::string::npos) << err;
  EXPECT_EQ(run_al("--sizes 10", dir, &err), 2);
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST(SurroundAl, QuickRunWritesEveryRowTablesAndPlots) {
  const fs::path data = data_dir();
  if (!fs::is_directory(data / "vehicles-64") || !fs::is_directory(data / "udacity-clips" / "gt")) {
    GTEST_SKIP() << "no vehicles-64 / udacity-clips at " << data << " (set SURROUND_DATA)";
  }
  const fs::path dir = fresh_dir("quick");
  std::string err;
  ASSERT_EQ(run_al("--quick --clip-frames on --data " + data.string() + " --out " + (dir / "out").string(), dir, &err), 0)
      << err;
  const auto results = nlohmann::json::parse(read(dir / "out" / "results.json"));
  ASSERT_EQ(results["rows"].size(), 8u);  // {hog, haar} x 4 methods x size 60
  for (const auto& row : results["rows"]) {
    EXPECT_EQ(row["positives"].get<int>() + row["negatives"].get<int>(), row["samples"].get<int>()) << row.dump();
    const double tpr = row["eval"]["all"]["tpr"];
    EXPECT_GE(tpr, 0.0);
    EXPECT_LE(tpr, 1.0);
    EXPECT_FALSE(row["eval"]["curve"].empty());
    if (row["method"] == "confidence-labelled" || row["method"] == "passive") {
      EXPECT_EQ(row["query_labelling_time_s"].get<double>(), 0.0);
    } else {
      EXPECT_GT(row["query_labelling_time_s"].get<double>(), 0.0);
    }
  }
  // The unannotated clip frames are independent frames (3 per clip in --quick), and every archived
  // sample cut from a clip is >= 3 frames from every annotated (evaluation) frame.
  EXPECT_EQ(results["data_counts"]["independent_clip_frames_shadow"].get<int>(), 3);
  EXPECT_EQ(results["data_counts"]["independent_clip_frames_small1"].get<int>(), 3);
  for (const auto& row : results["rows"]) {
    int n = 0;
    for (const auto& [source, decisions] : row["training_sources"].items()) {
      for (const auto& [decision, count] : decisions.items()) n += count.get<int>();
    }
    EXPECT_EQ(n, row["samples"].get<int>()) << row["training_sources"].dump();
  }
  std::map<std::string, std::vector<int>> annotated;
  for (const auto& [clip, video] : {std::pair<std::string, std::string>{"shadow", "project_video_shadow.mp4"},
                                    {"small1", "test_small1.mp4"}}) {
    std::ifstream frames(data / "udacity-clips" / "gt" / clip / "frames.txt");
    for (int f; frames >> f;) annotated[video].push_back(f);
    ASSERT_FALSE(annotated[video].empty()) << clip;
  }
  int clip_samples = 0;
  std::ifstream index(dir / "out" / "archive" / "hog-misclassification-60" / "index.jsonl");
  for (std::string line; std::getline(index, line);) {
    const auto e = nlohmann::json::parse(line);
    const std::string file = e["file"];
    const std::string video = fs::path(file).filename().string();
    if (!annotated.count(video)) continue;
    ++clip_samples;
    const int frame = e["frame"];
    for (const int a : annotated[video]) EXPECT_GE(std::abs(frame - a), 3) << file << " frame " << frame;
  }
  EXPECT_GT(clip_samples, 0);
  const std::string tables = read(dir / "out" / "tables.md");
  EXPECT_NE(tables.find("Query by misclassification"), std::string::npos);
  EXPECT_NE(tables.find("Labelling time"), std::string::npos);
  for (const char* png : {"al_haar_60_roc.png", "al_haar_60_fppf.png", "al_hog_60_fppf.png", "al_hog_60_roc.png"}) {
    const cv::Mat img = cv::imread((dir / "out" / png).string());
    ASSERT_FALSE(img.empty()) << png;
    EXPECT_EQ(img.cols, 940);
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "archive" / "haar-misclassification-60" / "index.jsonl"));
  fs::remove_all(dir);
}
#endif

}  // namespace
