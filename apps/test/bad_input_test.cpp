// The table of bad-input classes (docs/bad_input.md): every class writes one broken input into a
// temporary folder, from a small valid template broken one way, and runs every command that reads
// it through the real command line. Each must exit 2 with exactly one line on stderr,
// `error: <file>:<line>: <field>: expected <E>, got <F>`, naming the file (or `dmsnav <command>`),
// the line where one exists, the field and the expectation, and print nothing on stdout.
// `validate` and `run` (and `eval` for suites) must give the same file, line and field.
//
// DMSNAV_WRITE_BAD_INPUT_DOC=path regenerates the markdown table from this one; a normal run
// checks that the committed docs/bad_input.md lists every class, so the two cannot drift.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"

namespace dmsnav::app {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = DMSNAV_SOURCE_DIR;
const fs::path kExternal = "/work/shared/external";
constexpr const char* kTmp = "<tmp>";
constexpr std::size_t kMaxMessage = 600;  // a message quotes at most the offending line

// --- templates: each is valid on its own (Templates.AreValid checks it) ----------------------

// 40 x 30 cells at 0.1 m: a one-cell wall around a free room and a pillar at x 1.8..2.2,
// y 1.0..2.0 (binary PGM, map_server's default format).
std::string roomPgm() {
  constexpr int kWidth = 40, kHeight = 30;
  std::string out = "P5\n# bad_input_test room\n" + std::to_string(kWidth) + " " +
                    std::to_string(kHeight) + "\n255\n";
  for (int row = 0; row < kHeight; ++row) {
    const int y = kHeight - 1 - row;  // image row 0 is the top of the map
    for (int x = 0; x < kWidth; ++x) {
      const bool wall = x == 0 || y == 0 || x == kWidth - 1 || y == kHeight - 1;
      const bool pillar = x >= 18 && x < 22 && y >= 10 && y < 20;
      out += static_cast<char>(wall || pillar ? 0 : 254);
    }
  }
  return out;
}

const std::string kMapYaml =
    "image: map.pgm\n"
    "mode: trinary\n"
    "resolution: 0.1\n"
    "origin: [0.0, 0.0, 0.0]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.25\n";

const std::string kScenario =
    "# bad_input_test: a short stand-still episode in the room\n"
    "name: bad_input_room\n"
    "map: map.yaml\n"
    "robot: {preset: turtlebot3_waffle_pi, start: [0.6, 0.6, 0.0]}\n"
    "goal: [3.4, 0.6, 0.0]\n"
    "time_limit: 1\n"
    "end_on_collision: true\n"
    "pedestrians:\n"
    "  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: pingpong, phase: random}\n"
    "faults:\n"
    "  - {target: lidar, at: {time: 0.5}, kind: dropout, restarts_needed: 1}\n"
    "expect: [reach_goal, no_collision]\n";

const std::string kTrajectoryPedestrian =
    "  - {trajectory: {file: peds.txt, id: 1, offset: [0.0, 1.0]}, radius: 0.2}\n";

const std::string kTrajectory =
    "0 1 1.0 1.0\n"
    "10 1 1.4 1.0\n"
    "20 1 1.8 1.0\n";

const std::string kSuite =
    "name: bad_input_suite\n"
    "systems: [none]\n"
    "runs: 1\n"
    "seed: 1\n"
    "scenarios:\n"
    "  - file: scenario.yaml\n"
    "    vary: {pedestrians[*].speed: [0.5, 1.0]}\n";

const std::string kTree =
    "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">\n"
    "  <BehaviorTree ID=\"MainTree\">\n"
    "    <Sequence name=\"Navigate\">\n"
    "      <ComputePathToPose goal=\"{goal}\" path=\"{path}\" planner_id=\"GridBased\"/>\n"
    "      <FollowPath path=\"{path}\" controller_id=\"FollowPath\"/>\n"
    "    </Sequence>\n"
    "  </BehaviorTree>\n"
    "</root>\n";

const std::string kParams =
    "bt_navigator:\n"
    "  ros__parameters:\n"
    "    default_server_timeout: 20\n"
    "controller_server:\n"
    "  ros__parameters:\n"
    "    controller_frequency: 20.0\n";

// --- text helpers ---------------------------------------------------------------------------

/// `text` with the first `from` replaced; a template that lost `from` is a bug in this test.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("template has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

/// The 1-based line of the first `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) throw std::logic_error("template has no '" + needle + "'");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::logic_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// --- the table ------------------------------------------------------------------------------

/// What every command of a class must print. `file` may hold `<tmp>`; line 0 means the message
/// has no line, -1 that any line (or none) will do (a key that is missing has no line of its own).
struct Expect {
  std::string file{};
  int line{0};
  std::string field{};
  std::string expected{};           // a distinctive part of the text after "expected "
  std::vector<std::string> also{};  // more parts the message must hold (e.g. a second line)
};

/// A folder holding one broken input.
class Workspace {
 public:
  explicit Workspace(fs::path dir) : dir_(std::move(dir)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  const fs::path& dir() const { return dir_; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  /// The valid room: map.yaml, map.pgm, scenario.yaml (what most classes then break).
  void room(const std::string& scenario = kScenario, const std::string& map = kMapYaml) const {
    write("map.pgm", roomPgm());
    write("map.yaml", map);
    write("scenario.yaml", scenario);
  }

 private:
  fs::path dir_;
};

struct Case {
  std::string id;
  std::string input;  // for the doc: what was broken, and how
  std::vector<std::vector<std::string>> commands;
  std::function<Expect(const Workspace&)> setup;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.id; }

using Cmd = std::vector<std::string>;
const Cmd kValidateScenario{"validate", "<tmp>/scenario.yaml"};
const Cmd kRunScenario{"run", "<tmp>/scenario.yaml", "--system", "none"};
const Cmd kRunScenarioStd{"run", "<tmp>/scenario.yaml", "--system", "std"};
const Cmd kValidateMap{"validate", "<tmp>/map.yaml"};
const Cmd kValidateSuite{"validate", "<tmp>/suite.yaml"};
const Cmd kEvalSuite{"eval", "<tmp>/suite.yaml", "--out", "<tmp>/out", "--jobs", "1"};
const Cmd kValidateTree{"validate", "<tmp>/tree.xml"};
const Cmd kBtValidateTree{"bt", "validate", "<tmp>/tree.xml"};
const Cmd kValidateParams{"validate", "<tmp>/params.yaml"};

Cmd with(Cmd base, std::initializer_list<std::string> more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// A scenario class: `from` -> `to` in the scenario; the message names the scenario's line of
// `at` (the broken text unless said otherwise).
Case scenarioCase(std::string id, std::string input, std::string from, std::string to,
                  std::string field, std::string expected, std::string at = {}) {
  return {
      std::move(id), std::move(input), {kValidateScenario, kRunScenario}, [=](const Workspace& w) {
        const std::string text = replaced(kScenario, from, to);
        w.room(text);
        return Expect{"<tmp>/scenario.yaml", lineOf(text, at.empty() ? to : at), field, expected};
      }};
}

// A map YAML class: read by `validate map.yaml` and by every scenario on the map.
Case mapCase(std::string id, std::string input, std::string from, std::string to, std::string field,
             std::string expected, std::string at = {}) {
  return {std::move(id),
          std::move(input),
          {kValidateMap, kValidateScenario, kRunScenario},
          [=](const Workspace& w) {
            const std::string map = replaced(kMapYaml, from, to);
            w.room(kScenario, map);
            return Expect{"<tmp>/map.yaml", lineOf(map, at.empty() ? to : at), field, expected};
          }};
}

// A map whose image is broken: `validate map.yaml`, the scenario and the run name the map
// YAML's `image:` line (the image file itself has no line to name).
Case imageCase(std::string id, std::string input, std::string image_line,
               std::function<void(const Workspace&)> write_image, std::string expected) {
  return {std::move(id),
          std::move(input),
          {kValidateMap, kValidateScenario, kRunScenario},
          [=](const Workspace& w) {
            const std::string map = replaced(kMapYaml, "image: map.pgm", image_line);
            w.room(kScenario, map);
            write_image(w);
            return Expect{"<tmp>/map.yaml", 1, "image", expected};
          }};
}

// A suite class: `validate` and `eval` name the suite's line of `at`.
Case suiteCase(std::string id, std::string input, std::string from, std::string to,
               std::string field, std::string expected, std::string at = {}) {
  return {std::move(id), std::move(input), {kValidateSuite, kEvalSuite}, [=](const Workspace& w) {
            w.room();
            const std::string suite = replaced(kSuite, from, to);
            w.write("suite.yaml", suite);
            return Expect{"<tmp>/suite.yaml", lineOf(suite, at.empty() ? to : at), field, expected};
          }};
}

// A tree class: the tree alone (`validate`, `bt validate`) and as a scenario's `tree:` under std.
Case treeCase(std::string id, std::string input, std::function<std::string()> tree, int line,
              std::string field, std::string expected) {
  return {std::move(id),
          std::move(input),
          {kValidateTree, kBtValidateTree, kValidateScenario, kRunScenarioStd},
          [=](const Workspace& w) {
            w.room(replaced(kScenario, "time_limit: 1\n", "time_limit: 1\ntree: tree.xml\n"));
            w.write("tree.xml", tree());
            return Expect{"<tmp>/tree.xml", line, field, expected};
          }};
}

// A Nav2 parameter class: the file alone and as a scenario's `params:` under std.
Case paramsCase(std::string id, std::string input, std::function<std::string()> params,
                std::string at, std::string field, std::string expected) {
  return {std::move(id),
          std::move(input),
          {kValidateParams, kValidateScenario, kRunScenarioStd},
          [=](const Workspace& w) {
            w.room(replaced(kScenario, "time_limit: 1\n", "time_limit: 1\nparams: params.yaml\n"));
            const std::string text = params();
            w.write("params.yaml", text);
            return Expect{"<tmp>/params.yaml", lineOf(text, at), field, expected};
          }};
}

// A command-line class on a valid scenario or suite: the message names `dmsnav <command>`.
// A path the command cannot write names itself in the file's place (`file`).
Case optionCase(std::string id, std::string input, Cmd command, std::string field,
                std::string expected, std::string file = {}) {
  const std::string name = command.front() == "bt" ? "bt" : command.front();
  return {std::move(id), std::move(input), {std::move(command)}, [=](const Workspace& w) {
            w.room();
            w.write("suite.yaml", kSuite);
            return Expect{file.empty() ? "dmsnav " + name : file, 0, field, expected};
          }};
}

std::vector<Case> commandLineCases() {
  const Cmd run{"run", "<tmp>/scenario.yaml", "--system", "none"};
  const Cmd eval = kEvalSuite;
  std::vector<Case> out{
      {"cli_unknown_command",
       "`dmsnav fly`",
       {{"fly"}},
       [](const Workspace&) {
         return Expect{"dmsnav", 0, "command", "run", {"'fly'"}};
       }},
      {"cli_no_command",
       "`dmsnav` with no words",
       {Cmd{}},
       [](const Workspace&) {
         return Expect{"dmsnav", 0, "command", "run"};
       }},
      optionCase("run_unknown_option", "`--fast`", with(run, {"--fast"}), "--fast",
                 "a known option"),
      optionCase("run_missing_value", "`--seed` as the last word", with(run, {"--seed"}), "--seed",
                 "a value"),
      optionCase("run_repeated_flag", "`--seed 1 --seed 2`",
                 with(run, {"--seed", "1", "--seed", "2"}), "--seed", "once"),
      optionCase("run_seed_not_a_number", "`--seed x`", with(run, {"--seed", "x"}), "--seed",
                 "an integer below 2^53"),
      optionCase("run_seed_negative", "`--seed -1`", with(run, {"--seed", "-1"}), "--seed",
                 "an integer below 2^53"),
      optionCase("run_seed_2_53", "`--seed 9007199254740992` (2^53: JSON readers lose it)",
                 with(run, {"--seed", "9007199254740992"}), "--seed", "2^53"),
      optionCase("run_flag_equals_bad_value", "`--seed=x`", with(run, {"--seed=x"}), "--seed",
                 "an integer below 2^53"),
      optionCase("run_unknown_system", "`--system warp`",
                 {"run", "<tmp>/scenario.yaml", "--system", "warp"}, "--system", "std"),
      optionCase("run_no_scenario", "`dmsnav run` with no scenario", {"run"}, "SCENARIO", "one"),
      optionCase("run_two_scenarios", "two scenario files",
                 {"run", "<tmp>/scenario.yaml", "<tmp>/scenario.yaml"}, "SCENARIO", "one"),
      optionCase("run_out_in_proc", "`--out /proc/x` (cannot be created)",
                 with(run, {"--out", "/proc/x"}), "--out", "a folder dmsnav can write", "/proc/x"),
      optionCase("run_out_under_a_file", "`--out` below a regular file",
                 with(run, {"--out", "<tmp>/scenario.yaml/out"}), "--out",
                 "a folder dmsnav can write", "<tmp>/scenario.yaml/out"),
      optionCase("run_replay_in_proc", "`--replay /proc/x/r.html`",
                 with(run, {"--replay", "/proc/x/r.html"}), "--replay", "a file dmsnav can write",
                 "/proc/x/r.html"),
      optionCase("run_replay_under_a_file", "`--replay` below a regular file",
                 with(run, {"--replay", "<tmp>/scenario.yaml/r.html"}), "--replay",
                 "a file dmsnav can write", "<tmp>/scenario.yaml/r.html"),
      optionCase("eval_unknown_option", "`--fast`", with(eval, {"--fast"}), "--fast", "--runs"),
      optionCase("eval_missing_value", "`--runs` as the last word", with(eval, {"--runs"}),
                 "--runs", "a value"),
      optionCase("eval_repeated_flag", "`--runs 1 --runs 2`",
                 with(eval, {"--runs", "1", "--runs", "2"}), "--runs", "once"),
      optionCase("eval_runs_zero", "`--runs 0`", with(eval, {"--runs", "0"}), "--runs",
                 "an integer from 1"),
      optionCase("eval_runs_negative", "`--runs -3`", with(eval, {"--runs", "-3"}), "--runs",
                 "integer"),
      optionCase("eval_runs_not_a_number", "`--runs many`", with(eval, {"--runs", "many"}),
                 "--runs", "integer"),
      optionCase("eval_jobs_zero", "`--jobs 0`",
                 {"eval", "<tmp>/suite.yaml", "--out", "<tmp>/out", "--jobs", "0"}, "--jobs",
                 "an integer from 1"),
      optionCase("eval_jobs_equals_bad_value", "`--jobs=two`",
                 {"eval", "<tmp>/suite.yaml", "--out", "<tmp>/out", "--jobs=two"}, "--jobs",
                 "integer"),
      optionCase("eval_seed_2_53", "`--seed 9007199254740993`",
                 with(eval, {"--seed", "9007199254740993"}), "--seed", "2^53"),
      optionCase("eval_unknown_system", "`--systems std,warp`",
                 with(eval, {"--systems", "std,warp"}), "--systems", "std"),
      optionCase("eval_empty_system_name", "`--systems std,,dms`",
                 with(eval, {"--systems", "std,,dms"}), "--systems", "names"),
      optionCase("eval_two_suites", "two suite files", with(eval, {"<tmp>/suite.yaml"}), "SUITE",
                 "one"),
      optionCase("eval_shard_3_of_2", "`--shard 3/2`", with(eval, {"--shard", "3/2"}), "--shard",
                 "0 <= I < N"),
      optionCase("eval_shard_garbage", "`--shard half`", with(eval, {"--shard", "half"}), "--shard",
                 "I/N"),
      optionCase("eval_replay_bad", "`--replay sometimes`", with(eval, {"--replay", "sometimes"}),
                 "--replay", "failures"),
      optionCase("eval_out_in_proc", "`--out /proc/x`",
                 {"eval", "<tmp>/suite.yaml", "--out", "/proc/x", "--jobs", "1"}, "--out",
                 "a folder dmsnav can write", "/proc/x"),
      optionCase("eval_out_under_a_file", "`--out` below a regular file",
                 {"eval", "<tmp>/suite.yaml", "--out", "<tmp>/suite.yaml/out", "--jobs", "1"},
                 "--out", "a folder dmsnav can write", "<tmp>/suite.yaml/out"),
      optionCase("merge_no_folder", "`dmsnav merge` with no folder", {"merge"}, "DIR",
                 "at least 1"),
      optionCase("validate_no_file", "`dmsnav validate` with no file", {"validate"}, "FILE",
                 "at least 1"),
      optionCase("bt_unknown_subcommand", "`dmsnav bt fly`", {"bt", "fly"}, "command", "models"),
      {"eval_resume_other_campaign",
       "`eval --resume` into a folder holding another suite's campaign",
       {{"eval", "<tmp>/other.yaml", "--out", "<tmp>/out", "--jobs", "1", "--resume"}},
       [](const Workspace& w) {
         w.room();
         w.write("suite.yaml", kSuite);
         w.write("other.yaml", replaced(kSuite, "seed: 1", "seed: 2"));
         std::ostringstream first_out, first_err;
         const int code =
             runCli({"eval", w.path("suite.yaml"), "--out", w.path("out"), "--jobs", "1"},
                    first_out, first_err);
         if (code != kExitOk) {
           throw std::logic_error("the first campaign failed: " + first_err.str());
         }
         return Expect{"<tmp>/out/campaign.json", 0, "cells", "the campaign being resumed"};
       }},
      {"merge_missing_folder",
       "`dmsnav merge` of a folder that does not exist",
       {{"merge", "<tmp>/nowhere", "--out", "<tmp>/merged"}},
       [](const Workspace&) {
         return Expect{"<tmp>/nowhere/campaign.json", 0, "", "a campaign folder"};
       }},
      {"merge_not_a_campaign",
       "`dmsnav merge` of a folder that holds no campaign",
       {{"merge", "<tmp>/plain", "--out", "<tmp>/merged"}},
       [](const Workspace& w) {
         w.write("plain/notes.txt", "not a campaign\n");
         return Expect{"<tmp>/plain/campaign.json", 0, "", "a campaign folder"};
       }},
      {"bt_validate_missing_file",
       "`dmsnav bt validate` of a file that does not exist",
       {{"bt", "validate", "<tmp>/nowhere.xml"}, {"validate", "<tmp>/nowhere.xml"}},
       [](const Workspace&) {
         return Expect{"<tmp>/nowhere.xml", 0, "file", "an existing XML file"};
       }},
      {"validate_missing_file",
       "`dmsnav validate` of a file that does not exist",
       {{"validate", "<tmp>/nowhere.yaml"}, {"run", "<tmp>/nowhere.yaml"}},
       [](const Workspace&) {
         return Expect{"<tmp>/nowhere.yaml", 0, "", "existing"};
       }},
      {"validate_unknown_kind",
       "a YAML mapping that is no scenario, suite, map or params",
       {{"validate", "<tmp>/what.yaml"}},
       [](const Workspace& w) {
         w.write("what.yaml", "# what is this\ncolour: blue\n");
         return Expect{"<tmp>/what.yaml", 2, "", "a scenario"};
       }},
  };
  return out;
}

std::vector<Case> scenarioCases() {
  std::vector<Case> out{
      scenarioCase("scenario_syntax_error",
                   "a flow mapping without its `}` (the parser notices on the next line)",
                   "start: [0.6, 0.6, 0.0]}", "start: [0.6, 0.6, 0.0]", "", "valid YAML", "goal:"),
      {"scenario_duplicate_key",
       "`goal:` twice (the second one silently won or lost)",
       {kValidateScenario, kRunScenario},
       [](const Workspace& w) {
         const std::string text = kScenario + "goal: [3.0, 0.6, 0.0]\n";
         w.room(text);
         const int first = lineOf(text, "goal:");
         return Expect{"<tmp>/scenario.yaml",
                       lineOf(text, "goal: [3.0"),
                       "goal",
                       "each key once",
                       {std::to_string(first)}};
       }},
      scenarioCase("scenario_unknown_key", "a misspelt top-level key `time_limt`", "time_limit: 1",
                   "time_limt: 1", "time_limt", "a known key"),
      scenarioCase("scenario_wrong_type", "`time_limit: soon`", "time_limit: 1", "time_limit: soon",
                   "time_limit", "a number"),
      scenarioCase("scenario_out_of_range", "`time_limit: -5`", "time_limit: 1", "time_limit: -5",
                   "time_limit", "a number in [0.01"),
      scenarioCase("scenario_nan", "`time_limit: .nan`", "time_limit: 1", "time_limit: .nan",
                   "time_limit", "a finite number"),
      scenarioCase("scenario_inf", "`goal: [.inf, 0.6, 0.0]`", "goal: [3.4,", "goal: [.inf,",
                   "goal[0]", "a finite number"),
      scenarioCase("scenario_pose_too_short", "`goal: [3.4, 0.6]`", "goal: [3.4, 0.6, 0.0]",
                   "goal: [3.4, 0.6]", "goal", "3 numbers"),
      {"scenario_missing_name",
       "no `name:`",
       {kValidateScenario, kRunScenario},
       [](const Workspace& w) {
         w.room(replaced(kScenario, "name: bad_input_room\n", ""));
         return Expect{"<tmp>/scenario.yaml", -1, "name", "a value (the key is required)"};
       }},
      {"scenario_missing_map",
       "no `map:`",
       {kValidateScenario, kRunScenario},
       [](const Workspace& w) {
         w.room(replaced(kScenario, "map: map.yaml\n", ""));
         return Expect{"<tmp>/scenario.yaml", -1, "map", "a value (the key is required)"};
       }},
      scenarioCase("scenario_map_file_missing", "`map: nowhere.yaml`", "map: map.yaml",
                   "map: nowhere.yaml", "map", "an existing file"),
      scenarioCase("scenario_bad_preset", "`preset: roomba`", "preset: turtlebot3_waffle_pi",
                   "preset: roomba", "robot.preset", "turtlebot3_waffle_pi"),
      scenarioCase("scenario_goal_in_a_wall", "the goal inside the pillar", "goal: [3.4, 0.6, 0.0]",
                   "goal: [2.0, 1.5, 0.0]", "goal", "free cells"),
      scenarioCase("scenario_start_outside_the_map", "`start: [50.0, 50.0, 0.0]`",
                   "start: [0.6, 0.6, 0.0]", "start: [50.0, 50.0, 0.0]", "robot.start",
                   "inside the map"),
      {"scenario_random_poses_impossible",
       "`start: random` with a clearance no free cell of the room has",
       {kValidateScenario, kRunScenario},
       [](const Workspace& w) {
         const std::string text = replaced(kScenario, "start: [0.6, 0.6, 0.0]", "start: random") +
                                  "random_poses: {clearance: 5.0}\n";
         w.room(text);
         return Expect{"<tmp>/scenario.yaml", lineOf(text, "random_poses:"), "random_poses",
                       "room for"};
       }},
      scenarioCase("scenario_fault_bad_target", "`target: wheel`", "target: lidar", "target: wheel",
                   "faults[0].target", "one of: lidar"),
      scenarioCase("scenario_fault_bad_kind", "`kind: melt`", "kind: dropout", "kind: melt",
                   "faults[0].kind", "one of: dropout"),
      scenarioCase("scenario_fault_kind_for_another_target", "`target: planner, kind: dropout`",
                   "target: lidar", "target: planner", "faults[0].kind", "fits target"),
      scenarioCase("scenario_fault_negative_time", "`at: {time: -1.0}`", "at: {time: 0.5}",
                   "at: {time: -1.0}", "faults[0].at.time", "a number in [0"),
      scenarioCase("scenario_fault_no_trigger", "`at: {}`", "at: {time: 0.5}", "at: {}",
                   "faults[0].at", "at least one trigger"),
      scenarioCase("scenario_fault_bad_restarts", "`restarts_needed: sometimes`",
                   "restarts_needed: 1", "restarts_needed: sometimes", "faults[0].restarts_needed",
                   "an integer"),
      scenarioCase("scenario_pedestrian_short_waypoint", "a waypoint `[1.0]`",
                   "waypoints: [[1.0, 2.5],", "waypoints: [[1.0],", "pedestrians[0].waypoints[0]",
                   "2 numbers"),
      scenarioCase("scenario_pedestrian_waypoint_outside", "a waypoint at x = 80 m", "[1.8, 2.5]]",
                   "[80.0, 2.5]]", "pedestrians[0].waypoints[1]", "inside the map"),
      scenarioCase("scenario_pedestrian_no_waypoints", "`waypoints: []`",
                   "waypoints: [[1.0, 2.5], [1.8, 2.5]]", "waypoints: []",
                   "pedestrians[0].waypoints", "at least one waypoint"),
      scenarioCase("scenario_pedestrian_waypoints_not_a_list", "`waypoints: 3`",
                   "waypoints: [[1.0, 2.5], [1.8, 2.5]]", "waypoints: 3",
                   "pedestrians[0].waypoints", "a list"),
      scenarioCase("scenario_pedestrian_bad_mode", "`mode: zigzag`", "mode: pingpong",
                   "mode: zigzag", "pedestrians[0].mode", "one of: pingpong"),
      scenarioCase("scenario_pedestrian_phase_out_of_range", "`phase: 1.5`", "phase: random",
                   "phase: 1.5", "pedestrians[0].phase", "a fraction in [0, 1]"),
      scenarioCase("scenario_expect_unknown_name", "`expect: [reach_goal, fly]`",
                   "expect: [reach_goal, no_collision]", "expect: [reach_goal, fly]", "expect[1]",
                   "reach_goal"),
      scenarioCase("scenario_expect_restarted_bad_sensor", "`expect: [restarted: wheel]`",
                   "expect: [reach_goal, no_collision]", "expect: [restarted: wheel]", "restarted",
                   "one of: lidar"),
      scenarioCase("scenario_params_missing", "`params: nowhere.yaml`", "time_limit: 1\n",
                   "time_limit: 1\nparams: nowhere.yaml\n", "params", "an existing file",
                   "params:"),
      scenarioCase("scenario_tree_missing", "`tree: nowhere.xml`", "time_limit: 1\n",
                   "time_limit: 1\ntree: nowhere.xml\n", "tree", "an existing file", "tree:"),
      scenarioCase("scenario_trajectory_missing", "a pedestrian `trajectory: {file: nowhere.txt}`",
                   "  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: pingpong, "
                   "phase: random}\n",
                   "  - {trajectory: {file: nowhere.txt, id: 1}}\n",
                   "pedestrians[0].trajectory.file", "an existing file", "trajectory:"),
  };
  return out;
}

// ETH/UCY trajectory files (`frame id x y`) referenced by a scenario's pedestrian.
Case trajectoryCase(std::string id, std::string input, std::string trajectory, int line,
                    std::string field, std::string expected) {
  return {
      std::move(id), std::move(input), {kValidateScenario, kRunScenario}, [=](const Workspace& w) {
        w.room(replaced(kScenario,
                        "  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: "
                        "pingpong, phase: random}\n",
                        kTrajectoryPedestrian));
        w.write("peds.txt", trajectory);
        return Expect{"<tmp>/peds.txt", line, field, expected};
      }};
}

std::vector<Case> fileCases() {
  std::vector<Case> out{
      trajectoryCase("trajectory_not_a_number", "`10 1 1.4 abc` in the trajectory file",
                     replaced(kTrajectory, "10 1 1.4 1.0", "10 1 1.4 abc"), 2, "y",
                     "a finite number"),
      trajectoryCase("trajectory_short_line", "`10 1 1.4` (three columns)",
                     replaced(kTrajectory, "10 1 1.4 1.0", "10 1 1.4"), 2, "row", "4 columns"),
      {"trajectory_id_not_in_file",
       "a pedestrian's `id: 7` the trajectory file does not hold",
       {kValidateScenario, kRunScenario},
       [](const Workspace& w) {
         const std::string text =
             replaced(kScenario,
                      "  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: pingpong, "
                      "phase: random}\n",
                      replaced(kTrajectoryPedestrian, "id: 1", "id: 7"));
         w.room(text);
         w.write("peds.txt", kTrajectory);
         // The id is the scenario's word, so its line is the scenario's.
         return Expect{"<tmp>/scenario.yaml", lineOf(text, "id: 7"), "pedestrians[0].trajectory.id",
                       "a pedestrian id"};
       }},
      mapCase("map_negative_resolution", "`resolution: -0.1`", "resolution: 0.1",
              "resolution: -0.1", "resolution", "a number in [1e-06"),
      mapCase("map_zero_resolution", "`resolution: 0`", "resolution: 0.1", "resolution: 0",
              "resolution", "a number in [1e-06"),
      mapCase("map_short_origin", "`origin: [0.0, 0.0]`", "origin: [0.0, 0.0, 0.0]",
              "origin: [0.0, 0.0]", "origin", "3 numbers"),
      mapCase("map_origin_not_numbers", "`origin: [a, b, c]`", "origin: [0.0, 0.0, 0.0]",
              "origin: [a, b, c]", "origin[0]", "a number"),
      mapCase("map_thresholds_out_of_order", "`free_thresh: 0.7` above occupied_thresh 0.65",
              "free_thresh: 0.25", "free_thresh: 0.7", "free_thresh", "smaller than"),
      mapCase("map_threshold_above_one", "`occupied_thresh: 1.5`", "occupied_thresh: 0.65",
              "occupied_thresh: 1.5", "occupied_thresh", "a number in [0, 1]"),
      mapCase("map_bad_mode", "`mode: colour`", "mode: trinary", "mode: colour", "mode",
              "one of: trinary"),
      mapCase("map_bad_negate", "`negate: 2`", "negate: 0", "negate: 2", "negate", "true or false"),
      mapCase("map_unknown_key", "`resolutoin: 0.1` beside resolution", "mode: trinary",
              "mode: trinary\nresolutoin: 0.1", "resolutoin", "a known key", "resolutoin"),
      {"map_external_depot_zero_resolution",
       "Nav2's depot map (read in place) with `resolution: 0`",
       {{"validate", "<tmp>/depot.yaml"}},
       [](const Workspace& w) {
         const std::string text =
             replaced(replaced(readText(kExternal / "maps/depot.yaml"), "image: depot.pgm",
                               "image: " + (kExternal / "maps/depot.pgm").string()),
                      "resolution: 0.05", "resolution: 0");
         w.write("depot.yaml", text);
         return Expect{"<tmp>/depot.yaml", lineOf(text, "resolution:"), "resolution",
                       "a number in [1e-06"};
       }},
      imageCase(
          "map_image_missing", "`image: gone.pgm` (no such file)", "image: gone.pgm",
          [](const Workspace&) {}, "image"),
      imageCase(
          "map_image_is_a_folder", "`image: images` (a folder)", "image: images",
          [](const Workspace& w) { fs::create_directories(w.dir() / "images"); }, "image"),
      imageCase(
          "map_image_is_a_device", "`image: /dev/null`", "image: /dev/null",
          [](const Workspace&) {}, "image"),
      imageCase(
          "map_pgm_bad_header", "a PGM whose header says `P5 40 x`", "image: map.pgm",
          [](const Workspace& w) { w.write("map.pgm", "P5\n40 x\n255\n"); }, "PGM"),
      imageCase(
          "map_pgm_truncated", "a PGM cut after half its raster", "image: map.pgm",
          [](const Workspace& w) {
            const std::string full = roomPgm();
            w.write("map.pgm", full.substr(0, full.size() - 600));
          },
          "raster bytes"),
      imageCase(
          "map_pgm_zero_maxval", "a PGM with maxval 0", "image: map.pgm",
          [](const Workspace& w) { w.write("map.pgm", replaced(roomPgm(), "\n255\n", "\n0\n")); },
          "maxval"),
      imageCase(
          "map_png_not_a_png", "`image: map.png` holding text", "image: map.png",
          [](const Workspace& w) { w.write("map.png", "this is not an image\n"); }, "PNG"),
      imageCase(
          "map_png_bad_data", "`image: map.png` with PNG's signature and then junk",
          "image: map.png",
          [](const Workspace& w) {
            w.write("map.png", std::string("\x89PNG\r\n\x1a\n", 8) + "junk junk junk junk");
          },
          "PNG"),
  };
  return out;
}

std::vector<Case> suiteCases() {
  std::vector<Case> out{
      suiteCase("suite_syntax_error",
                "`systems: [none` (no `]`; the parser notices on the next line)", "systems: [none]",
                "systems: [none", "", "valid YAML", "runs:"),
      suiteCase("suite_missing_scenario_file", "`file: nowhere.yaml`", "file: scenario.yaml",
                "file: nowhere.yaml", "file", "an existing"),
      suiteCase("suite_vary_invalid_value", "`vary: {pedestrians[*].speed: [0.5, -3.0]}`",
                "[0.5, 1.0]", "[0.5, -3.0]", "pedestrians[*].speed", "a number in [0"),
      suiteCase("suite_vary_bad_path", "`vary: {pedestrian[*].speed: ...}` (no such field)",
                "pedestrians[*].speed", "pedestrian[*].speed", "pedestrian[*].speed",
                "an existing field"),
      suiteCase("suite_vary_unknown_leaf", "`vary: {pedestrians[*].sped: ...}`",
                "pedestrians[*].speed", "pedestrians[*].sped", "pedestrians[*].sped",
                "a known key"),
      suiteCase("suite_unknown_system", "`systems: [warp]`", "systems: [none]", "systems: [warp]",
                "systems", "std"),
      suiteCase("suite_runs_zero", "`runs: 0`", "runs: 1", "runs: 0", "runs", "an integer in [1"),
      suiteCase("suite_unknown_key", "`seeds: 1` for seed", "seed: 1", "seeds: 1", "seeds",
                "a known key"),
      suiteCase("suite_no_scenarios", "`scenarios: []`",
                "scenarios:\n  - file: scenario.yaml\n    vary: {pedestrians[*].speed: [0.5, "
                "1.0]}\n",
                "scenarios: []\n", "scenarios", "a non-empty list"),
      suiteCase("suite_duplicate_scenario_names", "the same scenario twice",
                "    vary: {pedestrians[*].speed: [0.5, 1.0]}\n", "  - file: ./scenario.yaml\n",
                "scenarios[1]", "unique", "./scenario.yaml"),
  };
  // The vary'd scenario is broken: the suite's entry line leads to the scenario's own line.
  out.push_back({"suite_scenario_broken",
                 "a suite entry whose scenario has `time_limit: soon`",
                 {kValidateSuite, kEvalSuite},
                 [](const Workspace& w) {
                   const std::string text =
                       replaced(kScenario, "time_limit: 1", "time_limit: soon");
                   w.room(text);
                   w.write("suite.yaml", kSuite);
                   return Expect{"<tmp>/scenario.yaml", lineOf(text, "time_limit:"), "time_limit",
                                 "a number"};
                 }});
  return out;
}

std::vector<Case> treeAndParamsCases() {
  std::vector<Case> out{
      treeCase(
          "tree_not_xml", "an unclosed `<Sequence>`",
          [] { return replaced(kTree, "    </Sequence>\n", ""); }, -1, "xml", "well-formed XML"),
      treeCase(
          "tree_unknown_node", "`<TeleportToGoal/>`",
          [] {
            return replaced(kTree, "<FollowPath path=\"{path}\" controller_id=\"FollowPath\"/>",
                            "<TeleportToGoal/>");
          },
          5, "TeleportToGoal", "a registered node"),
      treeCase(
          "tree_repeat_without_num_cycles", "`<Repeat>` without `num_cycles` (no default)",
          [] {
            return replaced(kTree, "<FollowPath path=\"{path}\" controller_id=\"FollowPath\"/>",
                            "<Repeat><FollowPath path=\"{path}\" "
                            "controller_id=\"FollowPath\"/></Repeat>");
          },
          5, "num_cycles", "a value"),
      treeCase(
          "tree_two_trees_no_main", "two `<BehaviorTree>`s and no `main_tree_to_execute`",
          [] {
            return replaced(replaced(kTree, " main_tree_to_execute=\"MainTree\"", ""), "</root>",
                            "  <BehaviorTree ID=\"Other\"><AlwaysSuccess/></BehaviorTree>\n"
                            "</root>");
          },
          1, "main_tree_to_execute", "several trees"),
      treeCase(
          "tree_subtree_missing", "`<SubTree ID=\"Recovery\"/>` naming no tree",
          [] {
            return replaced(kTree, "<FollowPath path=\"{path}\" controller_id=\"FollowPath\"/>",
                            "<SubTree ID=\"Recovery\"/>");
          },
          5, "<SubTree>.ID", "MainTree"),
      treeCase(
          "tree_unknown_port", "`controler_id=` on FollowPath",
          [] { return replaced(kTree, "controller_id=", "controler_id="); }, 5, "controler_id",
          "controller_id"),
      treeCase(
          "tree_bad_port_value", "`<Wait wait_duration=\"soon\"/>`",
          [] {
            return replaced(kTree, "<FollowPath path=\"{path}\" controller_id=\"FollowPath\"/>",
                            "<Wait wait_duration=\"soon\"/>");
          },
          5, "wait_duration", "number"),
      paramsCase(
          "params_misspelled_section", "`controler_server:` for controller_server",
          [] { return replaced(kParams, "controller_server:", "controler_server:"); },
          "controler_server:", "controler_server", "controller_server"),
      paramsCase(
          "params_wrong_type", "`controller_frequency: fast`",
          [] {
            return replaced(kParams, "controller_frequency: 20.0", "controller_frequency: fast");
          },
          "controller_frequency:", "controller_frequency", "a number"),
      paramsCase(
          "params_syntax_error",
          "`default: [1` (an unclosed list; the parser notices on the next line)",
          [] { return replaced(kParams, "    default_server_timeout: 20\n", "  default: [1\n"); },
          "controller_server:", "", "valid YAML"),
      paramsCase(
          "params_external_turtlebot3_misspelled",
          "TurtleBot3's Nav2 params (read in place) with `controler_server:`",
          [] {
            return replaced(readText(kExternal / "turtlebot3/waffle_pi_nav2_params.yaml"),
                            "\ncontroller_server:", "\ncontroler_server:");
          },
          "controler_server:", "controler_server", "controller_server"),
  };
  return out;
}

std::vector<Case> allCases() {
  std::vector<Case> out;
  for (auto part :
       {commandLineCases(), scenarioCases(), fileCases(), suiteCases(), treeAndParamsCases()}) {
    for (Case& c : part) out.push_back(std::move(c));
  }
  return out;
}

// --- running and checking -------------------------------------------------------------------

fs::path workspaceRoot() {
  return fs::temp_directory_path() / ("dmsnav_bad_input_" + std::to_string(::getpid()));
}

struct Outcome {
  std::vector<std::string> args{};  // as given, with <tmp>
  int code{0};
  std::string out{};
  std::string err{};  // with <tmp>
};

/// Captures what a library writes to file descriptor `fd` itself (libpng's default error
/// handler prints to fd 2): the real binary would show it to the user beside dmsnav's message.
class FdCapture {
 public:
  FdCapture(int fd, fs::path file) : fd_(fd), file_(std::move(file)) {
    std::fflush(nullptr);
    saved_ = ::dup(fd_);
    const int target = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(target, fd_);
    ::close(target);
  }
  FdCapture(const FdCapture&) = delete;
  FdCapture& operator=(const FdCapture&) = delete;
  ~FdCapture() { restore(); }
  /// Restores the descriptor and returns what was written to it.
  std::string release() {
    restore();
    return readText(file_);
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(nullptr);
    ::dup2(saved_, fd_);
    ::close(saved_);
    saved_ = -1;
  }
  int fd_;
  fs::path file_;
  int saved_{-1};
};

Outcome runCommand(const Cmd& command, const fs::path& dir) {
  std::vector<std::string> args;
  for (const std::string& word : command) args.push_back(replaceAll(word, kTmp, dir.string()));
  std::ostringstream out, err;
  FdCapture raw_out(STDOUT_FILENO, dir / ".raw_stdout");
  FdCapture raw_err(STDERR_FILENO, dir / ".raw_stderr");
  const int code = runCli(args, out, err);
  std::cout.flush();
  std::cerr.flush();
  const std::string printed_err = raw_err.release();
  const std::string printed_out = raw_out.release();
  return {command, code, replaceAll(printed_out + out.str(), dir.string(), kTmp),
          replaceAll(printed_err + err.str(), dir.string(), kTmp)};
}

/// Why `o` breaks the rule for `e`, or empty.
std::string violation(const Outcome& o, const Expect& e) {
  if (o.code != kExitBadInput) return "exit code " + std::to_string(o.code) + ", not 2";
  if (!o.out.empty()) return "stdout is not empty";
  const std::size_t newline = o.err.find('\n');
  if (newline == std::string::npos || newline + 1 != o.err.size()) {
    return "stderr is not exactly one line";
  }
  const std::string message = o.err.substr(0, newline);
  if (message.size() > kMaxMessage)
    return "the message is longer than " + std::to_string(kMaxMessage);
  if (message.find("ErrorID") != std::string::npos) return "a raw TinyXML code reaches the user";
  std::string location = "error: " + e.file;
  if (message.rfind(location, 0) != 0) return "it does not start with '" + location + "'";
  std::size_t rest = location.size();
  if (e.line > 0) {
    const std::string line = ":" + std::to_string(e.line) + ": ";
    if (message.compare(rest, line.size(), line) != 0) {
      return "it does not name line " + std::to_string(e.line);
    }
    rest += line.size();
  } else if (e.line == 0) {
    if (message.compare(rest, 2, ": ") != 0) return "a line number where none exists";
    rest += 2;
  } else {
    rest = message.find(": ", rest);
    if (rest == std::string::npos) return "no ': ' after the file";
    rest += 2;
  }
  const std::size_t expected = message.find("expected ", rest);
  if (expected == std::string::npos) return "no 'expected '";
  const std::string field = message.substr(rest, expected - rest);
  if (e.field.empty() ? !field.empty() : field.find(e.field) == std::string::npos) {
    return "field '" + field + "' is not '" + e.field + "'";
  }
  if (message.find(e.expected, expected) == std::string::npos) {
    return "the expectation lacks '" + e.expected + "'";
  }
  for (const std::string& part : e.also) {
    if (message.find(part) == std::string::npos) return "the message lacks '" + part + "'";
  }
  return {};
}

std::string commandLine(const Cmd& command) {
  std::string out = "dmsnav";
  for (const std::string& word : command) out += " " + word;
  return out;
}

struct CaseRun {
  Expect expect{};
  std::vector<Outcome> outcomes{};
};

CaseRun runCase(const Case& c) {
  const Workspace workspace(workspaceRoot() / c.id);
  CaseRun run;
  run.expect = c.setup(workspace);
  for (const Cmd& command : c.commands)
    run.outcomes.push_back(runCommand(command, workspace.dir()));
  fs::remove_all(workspace.dir());
  std::error_code ignored;
  fs::remove(workspaceRoot(), ignored);  // only once it is empty
  return run;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsTwoWithOneMessageNamingFileLineAndField) {
  const Case& c = GetParam();
  const CaseRun run = runCase(c);
  for (const Outcome& o : run.outcomes) {
    SCOPED_TRACE(commandLine(o.args));
    EXPECT_EQ(violation(o, run.expect), "")
        << "exit " << o.code << ", stderr: " << o.err << "stdout: " << o.out.substr(0, 300);
  }
}

INSTANTIATE_TEST_SUITE_P(Classes, BadInput, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return param.param.id;
                         });

TEST(BadInputTable, ClassIdsAreUniqueAndEnough) {
  std::set<std::string> ids;
  for (const Case& c : allCases()) EXPECT_TRUE(ids.insert(c.id).second) << c.id;
  EXPECT_GE(ids.size(), 70U);
}

// The templates the classes break must be valid, or a class would pass for the wrong reason:
// what validate accepts runs (exit 0, never 1).
TEST(BadInputTable, TemplatesAreValidAndRun) {
  const Workspace w(workspaceRoot() / "templates");
  w.room(replaced(kScenario, "time_limit: 1\n",
                  "time_limit: 1\ntree: tree.xml\nparams: params.yaml\n"));
  w.write("tree.xml", kTree);
  w.write("params.yaml", kParams);
  w.write("suite.yaml", kSuite);
  w.write("traj.yaml", replaced(kScenario,
                                "  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: "
                                "pingpong, phase: random}\n",
                                kTrajectoryPedestrian));
  w.write("peds.txt", kTrajectory);
  for (const Cmd& command :
       {Cmd{"validate", "<tmp>/map.yaml", "<tmp>/scenario.yaml", "<tmp>/suite.yaml",
            "<tmp>/tree.xml", "<tmp>/params.yaml", "<tmp>/traj.yaml"},
        Cmd{"bt", "validate", "<tmp>/tree.xml"}, kRunScenario, kRunScenarioStd,
        Cmd{"run", "<tmp>/traj.yaml", "--system", "none"}, kEvalSuite}) {
    const Outcome o = runCommand(command, w.dir());
    EXPECT_EQ(o.code, kExitOk) << commandLine(command) << "\n" << o.err;
  }
  fs::remove_all(w.dir());
  std::error_code ignored;
  fs::remove(workspaceRoot(), ignored);
}

TEST(BadInputTable, EverySubcommandHasHelp) {
  for (const char* command : {"run", "eval", "merge", "validate", "bt"}) {
    std::ostringstream out, err;
    EXPECT_EQ(runCli({command, "--help"}, out, err), kExitOk) << command << ": " << err.str();
    EXPECT_NE(out.str().find(std::string("dmsnav ") + command), std::string::npos) << command;
  }
}

// --- the doc --------------------------------------------------------------------------------

std::string cell(const std::string& text) {
  std::string out = replaceAll(replaceAll(text, "|", "\\|"), "\n", " ");
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string docFor(const std::vector<Case>& cases) {
  std::ostringstream md;
  md << "# Bad input: the classes and their messages\n\n"
        "Generated by `apps/test/bad_input_test.cpp` (run it with\n"
        "`DMSNAV_WRITE_BAD_INPUT_DOC=docs/bad_input.md`); do not edit by hand. Each class is one\n"
        "valid template (scenario, map, suite, tree, params) broken one way, run through every\n"
        "command that reads it. The rule: exit code 2 and one line on stderr,\n"
        "`error: <file>:<line>: <field>: expected <E>, got <F>` (`dmsnav <command>` in the\n"
        "file's place for command-line errors), nothing on stdout. The temporary folder is shown\n"
        "as `<tmp>`. *Wanted* is what the test checks (file, line, field, a part of the\n"
        "expectation); a class marked **open** does not meet it yet, and its message is the one\n"
        "printed today.\n\n"
        "| class | input | command | exit | message | wanted |\n"
        "|---|---|---|---|---|---|\n";
  int open = 0;
  for (const Case& c : cases) {
    const CaseRun run = runCase(c);
    std::string wanted = run.expect.file;
    if (run.expect.line > 0) wanted += ":" + std::to_string(run.expect.line);
    if (!run.expect.field.empty()) wanted += ": " + run.expect.field;
    wanted += ": expected ..." + run.expect.expected + "...";
    bool first = true;
    for (const Outcome& o : run.outcomes) {
      const std::string why = violation(o, run.expect);
      open += why.empty() ? 0 : 1;
      std::string message = o.err.empty() ? std::string("(nothing)") : o.err;
      if (message.size() > 400) message = message.substr(0, 400) + " ...";
      md << "| " << (first ? "`" + c.id + "`" : std::string()) << " | "
         << (first ? cell(c.input) : std::string()) << " | `" << cell(commandLine(o.args)) << "` | "
         << o.code << " | `" << cell(message) << "`"
         << (why.empty() ? std::string() : " **open**: " + cell(why)) << " | "
         << (first ? "`" + cell(wanted) + "`" : std::string()) << " |\n";
      first = false;
    }
  }
  md << "\n" << cases.size() << " classes; " << open << " command(s) open.\n";
  return md.str();
}

TEST(BadInputTable, WritesTheDocWhenAsked) {
  const char* path = std::getenv("DMSNAV_WRITE_BAD_INPUT_DOC");
  if (path == nullptr) GTEST_SKIP() << "set DMSNAV_WRITE_BAD_INPUT_DOC=path to regenerate the doc";
  std::ofstream(path) << docFor(allCases());
}

TEST(BadInputTable, TheDocListsEveryClass) {
  const std::string doc = readText(kSource / "docs/bad_input.md");
  for (const Case& c : allCases()) {
    EXPECT_NE(doc.find("| `" + c.id + "` |"), std::string::npos)
        << c.id
        << " is missing from docs/bad_input.md; regenerate it with "
           "DMSNAV_WRITE_BAD_INPUT_DOC";
  }
}

}  // namespace
}  // namespace dmsnav::app
