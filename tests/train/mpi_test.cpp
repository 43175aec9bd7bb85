// Data-parallel training over MPI, end to end through the command line: `mpirun -np 2
// dancenet train` must train the same run as one process with the same global batch (one
// step: the same weights and Adam moments; 50 steps: the same loss curve), and a rank killed
// mid-run must stop the whole run promptly with the last checkpoint intact, from which 1 or
// 2 ranks resume to the uninterrupted run's weights. A build without MPI compiles only the
// test of its refusal to run as several processes instead; tools/setup installs Open MPI,
// so CI runs the MPI ones. ctest label "mpi".
#include "dancenet/data/assemble.hpp"
#include "dancenet/train/batch.hpp"
#include "dancenet/train/checkpoint.hpp"
#include "dancenet/train/metrics.hpp"
#include "dancenet/train/order.hpp"
#include "train/train_fixture.hpp"

#include "common/command.hpp"
#include "common/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <filesystem>
#include <sstream>

namespace dancenet::train {
namespace {

namespace fs = std::filesystem;

#ifdef DANCENET_MPIEXEC
const std::string kMpiexec = DANCENET_MPIEXEC;
#else
const std::string kMpiexec;
#endif

std::string tiny_config() { return std::string(DANCENET_SOURCE_DIR) + "/configs/tiny.json"; }

// Songs of 5 to 30 beats in windows of 8: three are shorter than a window, so batches hold
// padded rows and the ranks' slices hold different numbers of valid steps.
std::string padded_cache(const std::string& dir) {
  std::vector<data::SongData> songs;
  const int beats[] = {20, 5, 30, 6, 24, 7, 18};
  for (int i = 0; i < 7; ++i) songs.push_back(data::testing::fake_song(i, beats[i]));
  const std::string path = dir + "/padded.cache";
  data::write_cache(path, data::assemble_cache(songs, {8, 4}, 0.15));
  return path;
}

// `dancenet ARGS` on `ranks` processes (0: without mpirun). As root, Open MPI wants both
// of its consent variables; --oversubscribe lets the ranks outnumber free cores.
std::string train_command(int ranks, const std::string& args) {
  const std::string program = std::string(DANCENET_BINARY) + " train " + args;
  if (ranks == 0) return program;
  return "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + kMpiexec + " --oversubscribe -np " +
         std::to_string(ranks) + " " + program;
}

std::string run_args(const std::string& cache, const std::string& out, const std::string& more) {
  return "--config " + tiny_config() + " --data " + cache + " --out " + out + " --free-validation off " + more;
}

// The kind of a state entry: weights, Adam's first or second moments, step counts.
std::string kind_of(const std::string& name) {
  for (const char* k : {".exp_avg_sq", ".exp_avg", ".steps"})
    if (name.size() > std::strlen(k) && name.compare(name.size() - std::strlen(k), std::strlen(k), k) == 0) return k;
  return "weights";
}

// The largest |a − b| of an entry relative to the largest |a| among all entries of its kind
// (and that entry's name). Per kind, not per entry: gradients that are zero in exact
// arithmetic (an attention key's bias: softmax ignores a shift) are rounding noise of 1e-10,
// whose relative differences mean nothing, and Adam's first step turns such noise into ±lr.
std::pair<double, std::string> max_relative_difference(const State& a, const State& b) {
  std::map<std::string, double> scale;
  for (const auto& [name, x] : a)
    for (float v : x.values) scale[kind_of(name)] = std::max(scale[kind_of(name)], std::abs(double(v)));
  std::pair<double, std::string> worst{0.0, ""};
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, x] : a) {
    auto it = b.find(name);
    if (it == b.end() || it->second.values.size() != x.values.size()) {
      ADD_FAILURE() << name << " is missing or mis-shaped";
      continue;
    }
    double diff = 0;
    for (size_t i = 0; i < x.values.size(); ++i) diff = std::max(diff, std::abs(double(x.values[i]) - it->second.values[i]));
    const double rel = diff / std::max(scale[kind_of(name)], 1e-30);
    if (rel > worst.first) worst = {rel, name};
  }
  return worst;
}

State state_of(const std::string& rundir) { return load_checkpoint(rundir + "/checkpoint.safetensors").state; }

#ifdef DANCENET_MPIEXEC  // a build with MPI: the multi-process tests

TEST(MpiTraining, OneStepOnTwoRanksEqualsOneProcess) {
  const test::TempDir tmp;
  const std::string cache = padded_cache(tmp.path());
  // The power of the test: a seed whose step 0 gives the two slices (3 and 2 of 5 rows) a
  // different share of the valid steps than of the rows, in both stages, so that a rank
  // weighting by rows alone (or equally) would be caught.
  uint64_t seed = 0;
  {
    const data::Cache c = data::Cache::open(cache);
    const auto windows = split_windows(c, data::Split::kTrain);
    auto uneven = [&](uint64_t s, int stage) {
      const std::vector<int> idx = DataOrder(int(windows.size()), 5, s, stage).batch_at(0);
      double mine = 0, all = 0;
      for (int k = 0; k < 5; ++k) (k < 3 ? mine : all) += valid_steps(windows[idx[k]], stage);
      return mine / (mine + all) != 3.0 / 5.0;
    };
    while (seed < 100 && !(uneven(seed, 1) && uneven(seed, 2))) ++seed;
    ASSERT_LT(seed, 100u) << "no seed pads the slices unevenly; choose other songs";
  }
  const std::string args = "--stage both --steps 1 --batch-size 5 --seed " + std::to_string(seed);
  const test::CommandResult one = test::run_command(train_command(0, run_args(cache, tmp.path() + "/one", args)));
  ASSERT_EQ(one.status, 0) << one;
  // Two ranks on this machine share memory (one copy of the weights, gradients read from
  // each other's blocks); with that switched off they reduce-scatter and all-gather through
  // MPI, as ranks on several machines do. Both must take one process's step.
  for (const char* shared : {"1", "0"}) {
    const std::string dir = tmp.path() + "/two" + shared;
    const test::CommandResult two = test::run_command(std::string("DANCENET_SHARED_MEMORY=") + shared + " " +
                                                      train_command(2, run_args(cache, dir, args)));
    ASSERT_EQ(two.status, 0) << two;
    // Weights and Adam moments of both networks of both stages (the moments are the
    // gradients, which the first Adam step's update, ±lr, does not show).
    const auto [rel, name] = max_relative_difference(state_of(tmp.path() + "/one"), state_of(dir));
    EXPECT_LE(rel, 1e-5) << "shared memory " << shared << ", worst: " << name;
    // Rank 0 alone prints: as many lines as one process.
    EXPECT_EQ(std::count(two.out.begin(), two.out.end(), '\n'), std::count(one.out.begin(), one.out.end(), '\n'))
        << two;
  }
}

// The ranks of one machine share memory unless told not to (what the one-step test's two
// runs rely on), as `bench train-step` reports.
TEST(MpiTraining, RanksOnOneMachineShareMemoryUnlessToldNot) {
  for (const char* shared : {"1", "0"}) {
    const std::string cmd = std::string("DANCENET_SHARED_MEMORY=") + shared +
                            " env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + kMpiexec +
                            " --oversubscribe -np 2 " + DANCENET_BINARY + " bench train-step --config " + tiny_config() +
                            " --no-reference --json --repeats 1";
    const test::CommandResult r = test::run_command(cmd);
    ASSERT_EQ(r.status, 0) << r;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("ranks"), 2);
    EXPECT_EQ(j.at("shared_memory"), std::string(shared) == "1") << r.out;
  }
}

TEST(MpiTraining, FiftyStepsOnTwoRanksGiveTheSameLossCurve) {
  const test::TempDir tmp;
  const std::string cache = padded_cache(tmp.path());
  const std::string args = "--stage both --steps 25 --batch-size 5 --log-every 1 --validate-every 5";
  const test::CommandResult one = test::run_command(train_command(0, run_args(cache, tmp.path() + "/one", args)));
  ASSERT_EQ(one.status, 0) << one;
  const test::CommandResult two = test::run_command(train_command(2, run_args(cache, tmp.path() + "/two", args)));
  ASSERT_EQ(two.status, 0) << two;
  const auto a = MetricsLog::read(tmp.path() + "/one/metrics.jsonl");
  const auto b = MetricsLog::read(tmp.path() + "/two/metrics.jsonl");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 50u + 10u);  // a line per step, a validation every 5 steps, both stages
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i]["step"], b[i]["step"]);
    ASSERT_EQ(a[i]["stage"], b[i]["stage"]);
    for (const char* key : {"loss_g", "loss_d", "loss_rec", "rec_error", "baseline_rec_error"}) {
      if (!a[i].contains(key)) continue;
      const double x = a[i][key], y = b[i][key];
      EXPECT_LE(std::abs(x - y), 1e-4 * std::max(1.0, std::abs(x)))
          << key << " at stage " << a[i]["stage"] << " step " << a[i]["step"] << ": " << x << " vs " << y;
    }
  }
}

TEST(MpiTraining, AKilledRankStopsTheRunWhichResumesOnOneOrTwoRanks) {
  const test::TempDir tmp;
  const std::string dir = tmp.path();
  const std::string cache = padded_cache(dir);
  const std::string common = " --stage 1 --batch-size 4 --validate-every 100000 --checkpoint-every 5 --log-every 5";
  // Start a long run; once its first checkpoint is on disk, kill -9 one rank (a child of
  // mpirun, itself the child of timeout) and time how long mpirun takes to end the run.
  std::ostringstream script;
  script << "timeout 120 " << train_command(2, run_args(cache, dir + "/run", "--steps 100000" + common))
         << " >/dev/null 2>" << dir << "/mpirun.err & mp=$!\n"
         << "for i in $(seq 1200); do [ -f " << dir << "/run/checkpoint.safetensors ] && break; sleep 0.05; done\n"
         << "mpirun=$(ps -o pid= --ppid $mp)\n"
         << "rank=$(ps -o pid= --ppid $mpirun | tail -n 1)\n"
         << "kill -9 $rank; t0=$(date +%s%N)\n"
         << "wait $mp; status=$?\n"
         << "echo $status $(( ($(date +%s%N) - t0) / 1000000 ))\n";
  const test::CommandResult killed = test::run_command(script.str());
  ASSERT_EQ(killed.status, 0) << killed;
  int status = 0;
  long ms = -1;
  std::istringstream(killed.out) >> status >> ms;
  EXPECT_NE(status, 0) << killed;
  EXPECT_NE(status, 124) << "mpirun did not end the run within 120 s of the kill";
  EXPECT_GE(ms, 0) << killed;
  EXPECT_LT(ms, 30000) << "ms from the kill to the end of the run";
  // The checkpoint is whole (it was renamed into place) and at a checkpoint step.
  const Checkpoint at_kill = load_checkpoint(dir + "/run/checkpoint.safetensors");
  const long done = at_kill.meta["progress"]["1"].get<long>();
  ASSERT_GE(done, 5);
  EXPECT_EQ(done % 5, 0);
  // From it, on one rank and on two, to a few steps past it; then one uninterrupted run.
  const long target = done + 10;
  const std::string to = " --steps " + std::to_string(target) + common;
  fs::copy(dir + "/run", dir + "/resumed2", fs::copy_options::recursive);
  const test::CommandResult r1 = test::run_command(train_command(0, run_args(cache, dir + "/run", to + " --resume")));
  ASSERT_EQ(r1.status, 0) << r1;
  const test::CommandResult r2 = test::run_command(train_command(2, run_args(cache, dir + "/resumed2", to + " --resume")));
  ASSERT_EQ(r2.status, 0) << r2;
  const test::CommandResult whole = test::run_command(train_command(0, run_args(cache, dir + "/whole", to)));
  ASSERT_EQ(whole.status, 0) << whole;
  const State reference = state_of(dir + "/whole");
  for (const std::string& resumed : {dir + "/run", dir + "/resumed2"}) {
    const auto [rel, name] = max_relative_difference(reference, state_of(resumed));
    EXPECT_LE(rel, 1e-4) << resumed << ", worst: " << name;
  }
  // The loss lines after the checkpoint are the uninterrupted run's.
  const auto reference_log = MetricsLog::read(dir + "/whole/metrics.jsonl");
  for (const std::string& resumed : {dir + "/run", dir + "/resumed2"})
    for (const auto& l : MetricsLog::read(resumed + "/metrics.jsonl")) {
      if (l.contains("split") || l["step"].get<long>() <= done) continue;
      const auto same = std::find_if(reference_log.begin(), reference_log.end(),
                                     [&](const nlohmann::json& r) { return !r.contains("split") && r["step"] == l["step"]; });
      ASSERT_NE(same, reference_log.end()) << l;
      for (const char* key : {"loss_g", "loss_d", "loss_rec"})
        EXPECT_LE(std::abs(l[key].get<double>() - (*same)[key].get<double>()), 1e-4 * std::max(1.0, std::abs(l[key].get<double>())))
            << resumed << " " << key << " at step " << l["step"];
    }
  // The log continues from the checkpoint: every logged step once, in order, up to the target.
  long last = 0;
  for (const auto& l : MetricsLog::read(dir + "/resumed2/metrics.jsonl")) {
    if (l.contains("split")) continue;
    EXPECT_GT(l["step"].get<long>(), last);
    last = l["step"];
  }
  EXPECT_EQ(last, target);
}

TEST(MpiTraining, RanksThatDisagreeAreRefusedWithOneLine) {
  const test::TempDir tmp;
  const std::string cache = padded_cache(tmp.path());
  // Rank 1 gets another seed (mpirun's MPMD form: one command per rank).
  const std::string base = run_args(cache, tmp.path() + "/run", "--stage 1 --steps 2 --batch-size 4");
  const std::string cmd = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + kMpiexec +
                          " --oversubscribe -np 1 " + DANCENET_BINARY + " train " + base + " : -np 1 " +
                          DANCENET_BINARY + " train " + base + " --seed 7";
  const test::CommandResult r = test::run_command(cmd);
  EXPECT_NE(r.status, 0) << r;
  EXPECT_NE(r.err.find("ranks do not train the same run as rank 0"), std::string::npos) << r;
  // One line from dancenet (rank 0's); the rest of stderr is mpirun's own report.
  size_t lines = 0;
  for (size_t at = r.err.find("dancenet:"); at != std::string::npos; at = r.err.find("dancenet:", at + 1)) ++lines;
  EXPECT_EQ(lines, 1u) << r;
  EXPECT_FALSE(fs::exists(tmp.path() + "/run/checkpoint.safetensors"));
  // A global batch smaller than the number of ranks.
  const test::CommandResult small = test::run_command(
      train_command(2, run_args(cache, tmp.path() + "/small", "--stage 1 --steps 1 --batch-size 1")));
  EXPECT_NE(small.status, 0) << small;
  EXPECT_NE(small.err.find("cannot be split over 2 ranks"), std::string::npos) << small;
}

#else  // a build without MPI: its refusal to be several processes

// The other side: a build without MPI started by a launcher as several processes would run
// independent copies of the run into one folder, so it refuses (the launcher's variable is
// set by hand here, as mpirun would set it).
TEST(MpiTraining, ABuildWithoutMpiRefusesToBeSeveralProcesses) {
  const test::TempDir tmp;
  const std::string cache = padded_cache(tmp.path());
  const test::CommandResult r = test::run_command(
      "env OMPI_COMM_WORLD_SIZE=2 " + train_command(0, run_args(cache, tmp.path() + "/run", "--stage 1 --steps 1")));
  EXPECT_NE(r.status, 0) << r;
  EXPECT_NE(r.err.find("built without MPI"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(tmp.path() + "/run/checkpoint.safetensors"));
}

#endif

}  // namespace
}  // namespace dancenet::train
