#include "dmsnav/eval/campaign.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/eval_command.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/results_file.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

using testing::fakeEpisode;
using testing::freshDir;
using testing::makePlan;

CampaignPlan smallPlan() {
  return makePlan("small", {{"a", "std", 6}, {"a", "dms", 6}, {"b", "std", 5}, {"b", "dms", 5}});
}

CampaignOptions optionsFor(const std::filesystem::path& dir, int jobs) {
  CampaignOptions options;
  options.out_dir = dir;
  options.jobs = jobs;
  return options;
}

std::size_t lineCount(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST(Campaign, ResultsAreIdenticalWithOneAndTwoJobs) {
  const CampaignPlan plan = smallPlan();
  const auto one = freshDir("jobs1");
  const auto two = freshDir("jobs2");
  runCampaign(plan, fakeEpisode(), optionsFor(one, 1));
  runCampaign(plan, fakeEpisode(), optionsFor(two, 2));
  const auto lines = testing::normalisedResults(one / "results.jsonl");
  EXPECT_EQ(lines.size(), plan.tasks.size());
  EXPECT_EQ(lines, testing::normalisedResults(two / "results.jsonl"));
  EXPECT_EQ(testing::summaryWithoutWallTime(one), testing::summaryWithoutWallTime(two));
  EXPECT_EQ(testing::readText(one / "report.md"), testing::readText(two / "report.md"));
}

TEST(Campaign, EverySystemMeetsTheSameSeeds) {
  const CampaignPlan plan = smallPlan();
  std::map<std::string, std::set<uint64_t>> seeds;
  for (const EpisodeTask& task : plan.tasks)
    seeds[task.scenario + "/" + task.system].insert(task.seed);
  EXPECT_EQ(seeds["a/std"], seeds["a/dms"]);
  EXPECT_EQ(seeds["b/std"], seeds["b/dms"]);
  EXPECT_EQ(seeds["a/std"].size(), 6u);
  EXPECT_NE(seeds["a/std"], seeds["b/std"]);
}

TEST(Campaign, AnAbortingEpisodeIsRecordedAsErrorAndTheCampaignFinishes) {
  const CampaignPlan plan = smallPlan();
  const uint64_t crash_seed = plan.tasks[3].seed;
  testing::FakeEpisodeOptions fake;
  fake.abort_seeds = {crash_seed};
  const auto dir = freshDir("abort");
  const CampaignRun run = runCampaign(plan, fakeEpisode(fake), optionsFor(dir, 2));
  ASSERT_EQ(run.results.size(), plan.tasks.size());
  int errors = 0;
  for (const EpisodeResult& result : run.results) {
    if (result.outcome != Outcome::kError) continue;
    ++errors;
    EXPECT_EQ(result.seed, crash_seed);
    EXPECT_NE(result.error_message.find("signal 6"), std::string::npos) << result.error_message;
  }
  EXPECT_EQ(errors, 2);  // the same seed in both systems
  const std::string summary = testing::readText(dir / "summary.json");
  EXPECT_NE(summary.find(std::to_string(crash_seed)), std::string::npos);
  EXPECT_NE(testing::readText(dir / "report.md").find("ended in `error`"), std::string::npos);
}

TEST(Campaign, AThrowingEpisodeIsRecordedWithItsMessage) {
  const CampaignPlan plan = smallPlan();
  testing::FakeEpisodeOptions fake;
  fake.throw_seeds = {plan.tasks[0].seed};
  const auto dir = freshDir("throw");
  const CampaignRun run = runCampaign(plan, fakeEpisode(fake), optionsFor(dir, 1));
  ASSERT_EQ(run.results.size(), plan.tasks.size());
  EXPECT_EQ(run.results[0].outcome, Outcome::kError);
  EXPECT_EQ(run.results[0].scenario, "a");
  EXPECT_NE(run.results[0].error_message.find("fake episode threw"), std::string::npos);
}

TEST(Campaign, KilledMidwayThenResumedLosesAndDuplicatesNothing) {
  const CampaignPlan plan =
      makePlan("kill", {{"a", "std", 20}, {"a", "dms", 20}, {"b", "std", 20}, {"b", "dms", 20}});
  const auto dir = freshDir("kill");
  testing::FakeEpisodeOptions slow;
  slow.sleep_us = 30'000;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::setpgid(0, 0);  // its own group, so the test can kill the campaign and its workers at once
    runCampaign(plan, fakeEpisode(slow), optionsFor(dir, 2));
    _exit(0);
  }
  ::setpgid(child, child);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lineCount(dir / "results.jsonl") < 12 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(-child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it could be killed";
  const ResultsFileContents before = readResultsFile(dir / "results.jsonl");
  ASSERT_GE(before.results.size(), 12u);
  ASSERT_LT(before.results.size(), plan.tasks.size());

  CampaignOptions resume = optionsFor(dir, 2);
  resume.resume = true;
  const CampaignRun run = runCampaign(plan, fakeEpisode(), resume);
  EXPECT_EQ(run.resumed, before.results.size());
  EXPECT_EQ(run.ran + run.resumed, plan.tasks.size());
  const ResultsFileContents after = readResultsFile(dir / "results.jsonl");
  EXPECT_FALSE(after.partial_tail);
  ASSERT_EQ(after.results.size(), plan.tasks.size());
  std::set<EpisodeKey> keys;
  for (const EpisodeResult& result : after.results) {
    EXPECT_TRUE(keys.insert({result.scenario, result.system, result.seed}).second)
        << "duplicate " << result.scenario << " " << result.system << " " << result.seed;
  }
  for (const EpisodeTask& task : plan.tasks) {
    EXPECT_TRUE(keys.count({task.scenario, task.system, task.seed}));
  }
  // What was there before the kill is kept line for line.
  for (std::size_t i = 0; i < before.lines.size(); ++i) EXPECT_EQ(after.lines[i], before.lines[i]);
  // And the result equals an uninterrupted campaign's.
  const auto clean = freshDir("kill_clean");
  runCampaign(plan, fakeEpisode(), optionsFor(clean, 1));
  EXPECT_EQ(testing::normalisedResults(clean / "results.jsonl"),
            testing::normalisedResults(dir / "results.jsonl"));
  EXPECT_EQ(testing::summaryWithoutWallTime(clean), testing::summaryWithoutWallTime(dir));
}

TEST(Campaign, ResumeCutsAPartialLastLine) {
  const CampaignPlan plan = smallPlan();
  const auto dir = freshDir("partial");
  runCampaign(plan, fakeEpisode(), optionsFor(dir, 1));
  const ResultsFileContents full = readResultsFile(dir / "results.jsonl");
  {
    std::ofstream out(dir / "results.jsonl", std::ios::trunc | std::ios::binary);
    for (std::size_t i = 0; i + 1 < full.lines.size(); ++i) out << full.lines[i] << "\n";
    out << full.lines.back().substr(0, full.lines.back().size() / 2);  // killed mid-write
  }
  CampaignOptions resume = optionsFor(dir, 1);
  resume.resume = true;
  const CampaignRun run = runCampaign(plan, fakeEpisode(), resume);
  EXPECT_EQ(run.ran, 1u);
  EXPECT_EQ(testing::normalisedResults(dir / "results.jsonl").size(), plan.tasks.size());
}

TEST(Campaign, ResumingADifferentCampaignIsBadInput) {
  const auto dir = freshDir("different");
  runCampaign(smallPlan(), fakeEpisode(), optionsFor(dir, 1));
  CampaignOptions resume = optionsFor(dir, 1);
  resume.resume = true;
  const CampaignPlan other = makePlan("small", {{"a", "std", 7}});
  EXPECT_THROW(runCampaign(other, fakeEpisode(), resume), InputError);
}

TEST(Campaign, AMalformedCompleteLineIsBadInputWithItsLine) {
  const auto dir = freshDir("malformed");
  std::ofstream(dir / "results.jsonl") << "{\"not\": \"an episode\"}\n";
  try {
    readResultsFile(dir / "results.jsonl");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(Campaign, WithoutResumeAnOldResultsFileStartsAfresh) {
  const CampaignPlan plan = smallPlan();
  const auto dir = freshDir("afresh");
  runCampaign(plan, fakeEpisode(), optionsFor(dir, 2));
  const CampaignRun again = runCampaign(plan, fakeEpisode(), optionsFor(dir, 2));
  EXPECT_EQ(again.ran, plan.tasks.size());
  EXPECT_EQ(testing::normalisedResults(dir / "results.jsonl").size(), plan.tasks.size());
}

TEST(Campaign, ReplaysAreWrittenForFailuresOnly) {
  const CampaignPlan plan = smallPlan();
  const auto dir = freshDir("replays");
  const CampaignRun run = runCampaign(plan, fakeEpisode(), optionsFor(dir, 2));
  std::size_t failures = 0;
  for (const EpisodeResult& result : run.results) failures += result.outcome != Outcome::kSuccess;
  std::ostringstream log;
  const auto files =
      writeReplays(plan, run.results, parseReplaySelection("failures"), fakeEpisode(), dir, 2, log);
  EXPECT_EQ(files.size(), failures) << log.str();
  EXPECT_EQ(log.str().find("differs"), std::string::npos) << log.str();
  for (const auto& file : files) EXPECT_TRUE(std::filesystem::exists(file));
  const auto two = writeReplays(plan, run.results, parseReplaySelection("2"), fakeEpisode(),
                                freshDir("replays2"), 1, log);
  EXPECT_EQ(two.size(), 2u);
  EXPECT_THROW(parseReplaySelection("some"), InputError);
}

TEST(Campaign, AReplayThatDiffersFromTheCountedEpisodeIsReported) {
  const CampaignPlan plan = smallPlan();
  const CampaignRun run = runCampaign(plan, fakeEpisode(), optionsFor(freshDir("nondet"), 1));
  const EpisodeFunction base = fakeEpisode();
  const EpisodeFunction drifting = [base](const EpisodeTask& task, const RunOptions& options) {
    EpisodeRun episode = base(task, options);
    episode.result.trajectory_hash += 1;  // as if recording changed the trajectory
    return episode;
  };
  std::ostringstream log;
  writeReplays(plan, run.results, parseReplaySelection("1"), drifting, freshDir("nondet_r"), 1,
               log);
  EXPECT_NE(log.str().find("differs from the counted episode"), std::string::npos) << log.str();
}

TEST(Campaign, ProgressLinesArePlainWhenNotATerminal) {
  const CampaignPlan plan = smallPlan();
  std::ostringstream progress;
  CampaignOptions options = optionsFor(freshDir("progress"), 2);
  options.progress.stream = &progress;
  options.progress.tty = false;
  runCampaign(plan, fakeEpisode(), options);
  const std::string text = progress.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("eval 22/22"), std::string::npos) << text;
  EXPECT_NE(text.find("std "), std::string::npos);
}

TEST(Campaign, ProgressRedrawsOneLineOnATerminal) {
  std::ostringstream progress;
  CampaignOptions options = optionsFor(freshDir("progress_tty"), 2);
  options.progress.stream = &progress;
  options.progress.tty = true;
  runCampaign(smallPlan(), fakeEpisode(), options);
  EXPECT_EQ(progress.str().front(), '\r');
  EXPECT_NE(progress.str().find("ep/s"), std::string::npos);
}

CampaignPlan plannedRuns(int runs) {
  return makePlan("extend", {{"a", "std", runs}, {"a", "dms", runs}, {"b", "std", runs}});
}

// docs/campaigns.md: seeds depend on the run index only, so `--runs N --resume` extends a
// finished campaign, and the result is the campaign run with N runs from the start.
TEST(Campaign, ResumingWithMoreRunsExtendsToAFreshCampaignsResults) {
  const auto dir = freshDir("extend");
  runCampaign(plannedRuns(3), fakeEpisode(), optionsFor(dir, 2));
  CampaignOptions resume = optionsFor(dir, 2);
  resume.resume = true;
  const CampaignRun run = runCampaign(plannedRuns(7), fakeEpisode(), resume);
  EXPECT_EQ(run.resumed, 9u);
  EXPECT_EQ(run.ran, 12u);
  const auto fresh = freshDir("extend_fresh");
  runCampaign(plannedRuns(7), fakeEpisode(), optionsFor(fresh, 1));
  EXPECT_EQ(testing::normalisedResults(dir / "results.jsonl"),
            testing::normalisedResults(fresh / "results.jsonl"));
  EXPECT_EQ(testing::summaryWithoutWallTime(dir), testing::summaryWithoutWallTime(fresh));
  EXPECT_EQ(testing::readText(dir / "report.md"), testing::readText(fresh / "report.md"));
  EXPECT_EQ(readCampaignPlan(dir).tasks.size(), 21u);
  // Back to fewer runs: nothing to run, the report counts the planned runs only.
  const CampaignRun cut = runCampaign(plannedRuns(2), fakeEpisode(), resume);
  EXPECT_EQ(cut.ran, 0u);
  EXPECT_EQ(cut.results.size(), 6u);
  const auto fresh2 = freshDir("extend_fresh2");
  runCampaign(plannedRuns(2), fakeEpisode(), optionsFor(fresh2, 1));
  EXPECT_EQ(testing::summaryWithoutWallTime(dir), testing::summaryWithoutWallTime(fresh2));
}

// After a resume the progress line counts the whole campaign: the kept episodes are done and in
// the success rates, so its last line equals an uninterrupted campaign's.
TEST(Campaign, ProgressAfterAResumeShowsTheWholeCampaignsRates) {
  const auto fresh = freshDir("progress_whole");
  std::ostringstream whole;
  CampaignOptions options = optionsFor(fresh, 1);
  options.progress.stream = &whole;
  runCampaign(plannedRuns(8), fakeEpisode(), options);

  const auto dir = freshDir("progress_resume");
  runCampaign(plannedRuns(3), fakeEpisode(), optionsFor(dir, 1));
  std::ostringstream resumed;
  options = optionsFor(dir, 1);
  options.resume = true;
  options.progress.stream = &resumed;
  runCampaign(plannedRuns(8), fakeEpisode(), options);
  auto lastLine = [](const std::string& text) {
    const std::string line = text.substr(text.rfind('\n', text.size() - 2) + 1);
    // Drop the rate and ETA, which are of this invocation.
    return line.substr(0, line.find("  ")) + line.substr(line.find("/s") + 2);
  };
  EXPECT_EQ(lastLine(resumed.str()).rfind("eval 24/24", 0), 0u) << resumed.str();
  EXPECT_EQ(lastLine(resumed.str()), lastLine(whole.str())) << resumed.str() << whole.str();
}

// The report links each replay it wrote, on the row of the episode it shows.
TEST(Campaign, TheReportLinksTheReplaysBesideTheirEpisodes) {
  const CampaignPlan plan = smallPlan();
  const auto dir = freshDir("replay_links");
  const CampaignRun run = runCampaign(plan, fakeEpisode(), optionsFor(dir, 2));
  EXPECT_EQ(testing::readText(dir / "report.md").find("replays/"), std::string::npos);
  std::ostringstream log;
  const auto files =
      writeReplays(plan, run.results, parseReplaySelection("all"), fakeEpisode(), dir, 2, log);
  ASSERT_EQ(files.size(), plan.tasks.size()) << log.str();
  const std::string report = testing::readText(dir / "report.md");
  for (const EpisodeResult& result : run.results) {
    const std::string name = replayFileName(result.scenario, result.system, result.seed);
    ASSERT_TRUE(std::filesystem::exists(dir / "replays" / name)) << name;
    const std::size_t link = report.find("](replays/" + name + ")");
    ASSERT_NE(link, std::string::npos) << name << "\n" << report;
    const std::size_t row = report.rfind('\n', link) + 1;
    const std::string line = report.substr(row, report.find('\n', link) - row);
    EXPECT_EQ(line.rfind("| " + result.scenario + " | " + result.system + " | ", 0), 0u) << line;
    EXPECT_NE(line.find(" " + std::to_string(result.seed) + " "), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace dmsnav::eval

namespace dmsnav::eval {
namespace {

const std::filesystem::path kSuiteData = std::filesystem::path(DMSNAV_TEST_DATA_DIR) / "suite";

CommandEnvironment testEnvironment() {
  CommandEnvironment environment;
  environment.env = [](const std::string&) { return std::optional<std::string>(); };
  environment.suites_dir = std::filesystem::path(DMSNAV_SOURCE_DIR) / "suites";
  return environment;
}

int evalCommand(std::vector<std::string> args, const CommandEnvironment& environment,
                std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int code = runEvalCommand(args, out, err, environment);
  if (err_text) *err_text = err.str();
  return code;
}

void requireWorld() {
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds" /
                               "dynamic_world.yaml")) {
    GTEST_SKIP() << "worlds/dynamic_world.yaml is not in this tree yet";
  }
}

TEST(EvalCommand, RealEpisodesAreIdenticalWithOneAndTwoJobsAndACrashIsAnError) {
  requireWorld();
  const auto one = testing::freshDir("real1");
  const auto two = testing::freshDir("real2");
  const std::string suite = (kSuiteData / "real.yaml").string();
  std::string err;
  ASSERT_EQ(evalCommand({suite, "--jobs", "1", "--out", one.string()}, testEnvironment(), &err), 0)
      << err;
  ASSERT_EQ(evalCommand({suite, "--jobs", "2", "--out", two.string()}, testEnvironment(), &err), 0)
      << err;
  const auto lines = testing::normalisedResults(one / "results.jsonl");
  ASSERT_EQ(lines.size(), 2u * (2u * 2u + 1u));
  EXPECT_EQ(lines, testing::normalisedResults(two / "results.jsonl"));
  EXPECT_EQ(testing::summaryWithoutWallTime(one), testing::summaryWithoutWallTime(two));
  EXPECT_EQ(testing::readText(one / "report.md"), testing::readText(two / "report.md"));
  const ResultsFileContents results = readResultsFile(one / "results.jsonl");
  int crashed = 0;
  for (const EpisodeResult& result : results.results) {
    if (result.scenario != "crash_test") {
      EXPECT_NE(result.outcome, Outcome::kError) << result.error_message;
      continue;
    }
    ++crashed;
    EXPECT_EQ(result.outcome, Outcome::kError);
    EXPECT_NE(result.error_message.find("signal 6"), std::string::npos) << result.error_message;
  }
  EXPECT_EQ(crashed, 2);
}

TEST(EvalCommand, RunsAFileSuiteWithAFakeEpisodeAndSaysWhereTheReportIs) {
  requireWorld();
  CommandEnvironment environment = testEnvironment();
  environment.episode = testing::fakeEpisode();
  environment.known_systems = {"std", "dms"};
  const auto dir = testing::freshDir("command");
  std::ostringstream out, err;
  ASSERT_EQ(runEvalCommand({(kSuiteData / "sweep.yaml").string(), "--runs", "2", "--out",
                            dir.string(), "--replay", "1"},
                           out, err, environment),
            0)
      << err.str();
  EXPECT_NE(out.str().find((dir / "report.md").string()), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("replays: 1"), std::string::npos) << out.str();
  EXPECT_EQ(testing::normalisedResults(dir / "results.jsonl").size(), 2u * 4u * 2u);
}

TEST(EvalCommand, BadInputExitsWithTwo) {
  requireWorld();
  CommandEnvironment environment = testEnvironment();
  environment.episode = testing::fakeEpisode();
  environment.known_systems = {"none", "std"};
  const std::string suite = (kSuiteData / "sweep.yaml").string();
  const std::string out = testing::freshDir("bad").string();
  std::string err;
  EXPECT_EQ(evalCommand({suite, "--systems", "dms", "--out", out}, environment, &err), 2);
  EXPECT_NE(err.find("--systems"), std::string::npos) << err;
  EXPECT_EQ(evalCommand({suite, "--jobs", "two"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--runs", "0"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--shard", "2/2"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--shard", "auto"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--replay", "some"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--frobnicate"}, environment), 2);
  EXPECT_EQ(evalCommand({suite, suite}, environment), 2);
  EXPECT_EQ(evalCommand({suite, "--out"}, environment), 2);
  EXPECT_EQ(evalCommand({"no_such_suite.yaml"}, environment, &err), 2);
  EXPECT_NE(err.find("no_such_suite.yaml"), std::string::npos) << err;
}

TEST(EvalCommand, FindsTheShippedSuitesFromABuildTreeOrTheDataDir) {
  const std::filesystem::path source(DMSNAV_SOURCE_DIR);
  const auto none = [](const std::string&) { return std::optional<std::string>(); };
  EXPECT_EQ(findSuitesDir(source / "build" / "release" / "apps" / "dmsnav", none),
            source / "suites");
  const auto data = [&](const std::string& name) {
    return name == "DMSNAV_DATA_DIR" ? std::optional<std::string>(source.string())
                                     : std::optional<std::string>();
  };
  EXPECT_EQ(findSuitesDir("/nonexistent/bin/dmsnav", data), source / "suites");
  EXPECT_TRUE(isBuiltinSuite("thesis"));
  EXPECT_FALSE(isBuiltinSuite("thesis.yaml"));
}

}  // namespace
}  // namespace dmsnav::eval
