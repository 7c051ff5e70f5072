// Runs the real executables the way a user does and checks what they print and return.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Run {
  int status = -1;
  std::string out;  // stdout and stderr together
};

Run run(const std::string& command) {
  Run r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) r.out += buf.data();
  const int raw = ::pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

const std::string kOnboard = SNBV_ONBOARD_EXE;
const std::string kCandump = SNBV_CANDUMP_EXE;
#if defined(SNBV_SIL_EXE)  // SNBV_BUILD_SIL=ON
const std::string kSil = SNBV_SIL_EXE;
#endif
const std::string kSource = SNBV_SOURCE_DIR;
const std::string kBad = kSource + "/tests/data/bad_config/";

Run onboardWith(const std::string& file) {
  return run(kOnboard + " --config " + file);
}

/// snbv_onboard given tests/data/bad_config/`file` stops with status 2 and prints `message`.
void expectBadConfig(const std::string& file, const std::string& message) {
  SCOPED_TRACE(file);
  const auto r = onboardWith(kBad + file);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
}

/// Writes `text` to `path`; false if it cannot be opened.
[[nodiscard]] bool writeFile(const std::string& path, const char* text) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fputs(text, f);
  std::fclose(f);
  return true;
}

}  // namespace

TEST(SnbvOnboard, HelpExitsZero) {
  const auto r = run(kOnboard + " --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Usage: snbv_onboard"), std::string::npos);
}

TEST(SnbvOnboard, ShippedConfigIsValidAndItSaysWhatItRuns) {
  const auto r = run(kOnboard + " --print-plan --config " + kSource + "/config/onboard.yaml");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("configuration valid"), std::string::npos);
  EXPECT_NE(r.out.find("runs:"), std::string::npos);
  EXPECT_NE(r.out.find("control"), std::string::npos);
}

TEST(SnbvOnboard, WithoutItsBusItStopsWithAMessage) {
  // The SIL config's emulated bus hub is not running here: start-up fails cleanly.
  const std::string cfg = ::testing::TempDir() + "/nobus.yaml";
  const std::string state = "service:\n  state_dir: " + ::testing::TempDir() + "/nobus_state\n";
  ASSERT_TRUE(writeFile(
      cfg, ("link:\n  transport: emulated\n  emulated_bus: /nonexistent-dir/snbv-canbus\n" + state).c_str()));
  const auto r = onboardWith(cfg);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("emulated CAN bus"), std::string::npos) << r.out;
}

TEST(SnbvOnboard, SilConfigIsValid) {
  EXPECT_EQ(run(kOnboard + " --check --config " + kSource + "/config/sil_onboard.yaml").status, 0);
}

/// `--describe-config` rows: dotted key -> default as printed ("| `key` | allowed | default | meaning |").
std::map<std::string, std::string> describedDefaults(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t key_end = line.find('`', 3);
    const std::size_t allowed_end = line.find(" | ", key_end + 4);
    const std::size_t default_end = line.find(" | ", allowed_end + 3);
    if (key_end == std::string::npos || allowed_end == std::string::npos || default_end == std::string::npos)
      continue;
    out[line.substr(3, key_end - 3)] = line.substr(allowed_end + 3, default_end - allowed_end - 3);
  }
  return out;
}

/// `--print-config` leaves: dotted key -> value as printed ("  key: value  # allowed").
std::map<std::string, std::string> printedValues(const std::string& text) {
  std::map<std::string, std::string> out;
  std::vector<std::string> path;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t indent = line.find_first_not_of(' ');
    const std::size_t colon = line.find(':', indent);
    if (indent == std::string::npos || colon == std::string::npos) continue;
    path.resize(indent / 2);
    const std::string key = line.substr(indent, colon - indent);
    const std::size_t comment = line.find("  # ", colon);
    const std::string value =
        line.substr(colon + 1, comment == std::string::npos ? std::string::npos : comment - colon - 1);
    if (value.empty()) {  // a section: its keys follow, indented
      path.push_back(key);
      continue;
    }
    std::string dotted;
    for (const auto& p : path) dotted += p + ".";
    out[dotted + key] = value.substr(value.find_first_not_of(' '));
  }
  return out;
}

// Issue 20: what --describe-config calls a key's default is what a key no file sets
// gets: every key, with an onboard file that sets one key and a planner file that sets
// only its kind (the planner files hold overrides only).
TEST(SnbvOnboard, DescribeConfigShowsTheValueAMissingKeyGets) {
  const auto described = run(kOnboard + " --describe-config");
  ASSERT_EQ(described.status, 0) << described.out;
  const std::string file = ::testing::TempDir() + "snbv_one_key.yaml";
  ASSERT_TRUE(writeFile(file, "mapping:\n  voxel_size_m: 0.10\n"));
  const auto printed = run(kOnboard + " --config " + file + " --planner " + kSource +
                           "/config/planner/frontier.yaml --print-config");
  ASSERT_EQ(printed.status, 0) << printed.out;
  const auto defaults = describedDefaults(described.out);
  auto values = printedValues(printed.out);
  ASSERT_GT(defaults.size(), 150u);  // every leaf of the onboard schema
  EXPECT_EQ(values.size(), defaults.size());
  EXPECT_EQ(values.at("planning.kind"), "\"frontier\"");  // the one key the files set otherwise
  values["planning.kind"] = defaults.at("planning.kind");
  for (const auto& [key, value] : defaults) {
    ASSERT_TRUE(values.count(key)) << key << " is described but not printed";
    EXPECT_EQ(values.at(key), value) << key;
  }
  std::remove(file.c_str());
}

TEST(SnbvOnboard, BadCommandLine) {
  EXPECT_EQ(run(kOnboard + " --frobnicate").status, 64);
}

TEST(SnbvOnboard, UnknownKey) {
  expectBadConfig("unknown_key.yaml",
                  "unknown_key.yaml:3: mapping.voxle_size_m: unknown key (did you mean 'voxel_size_m'?); "
                  "allowed: keys of 'mapping': voxel_size_m,");
}

TEST(SnbvOnboard, WrongType) {
  expectBadConfig("wrong_type.yaml",
                  "wrong_type.yaml:4: planning.rrt.max_nodes: 'many' is not an integer; "
                  "allowed: an integer in [2, 100000] nodes");
}

TEST(SnbvOnboard, FractionalInteger) {
  expectBadConfig("fractional_int.yaml",
                  "fractional_int.yaml:3: planning.termination.c_thre: '2.5' is not an integer");
}

TEST(SnbvOnboard, OutOfRange) {
  expectBadConfig("out_of_range.yaml",
                  "out_of_range.yaml:3: mapping.voxel_size_m: 5.0 is out of range; "
                  "allowed: a number in [0.01, 1] m");
}

TEST(SnbvOnboard, DuplicateKey) {
  expectBadConfig("duplicate_key.yaml",
                  "duplicate_key.yaml:4: link.node_id: duplicate key (first given at line 2)");
}

TEST(SnbvOnboard, BadChoice) {
  expectBadConfig("bad_choice.yaml",
                  "bad_choice.yaml:2: link.transport: 'ethernet' is not a known choice; "
                  "allowed: one of: socketcan, emulated");
}

TEST(SnbvOnboard, CrossKeyRule) {
  expectBadConfig("same_node_ids.yaml",
                  "same_node_ids.yaml:3: link.autopilot_node_id: the autopilot cannot share our node id");
}

TEST(SnbvOnboard, SyntaxError) {
  const auto r = onboardWith(kBad + "syntax_error.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("syntax_error.yaml:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("YAML syntax error"), std::string::npos) << r.out;
}

TEST(SnbvOnboard, MissingFile) {
  expectBadConfig("does_not_exist.yaml",
                  "does_not_exist.yaml: cannot open config file (No such file or directory)");
}

TEST(SnbvOnboard, PrintConfigIsLoadableYaml) {
  const auto dump = run(kOnboard + " --print-config --config " + kSource + "/config/onboard.yaml");
  ASSERT_EQ(dump.status, 0);
  EXPECT_NE(dump.out.find("voxel_size_m: 0.1"), std::string::npos);
  const std::string tmp = ::testing::TempDir() + "/printed.yaml";
  ASSERT_TRUE(writeFile(tmp, dump.out.c_str()));
  EXPECT_EQ(run(kOnboard + " --check --config " + tmp).status, 0);
}

/// `exe --version` prints "<name> <project version> (git <12 hex digits>[-dirty])" and exits 0
/// (or "git unknown" when built outside a git checkout).
void expectVersion(const std::string& exe, const std::string& name) {
  SCOPED_TRACE(name);
  const auto r = run(exe + " --version");
  EXPECT_EQ(r.status, 0);
  // Parsed by hand: GCC 12's std::regex trips -Wmaybe-uninitialized in the ASan build.
  const std::string prefix = name + " " + SNBV_VERSION + " (git ";
  ASSERT_EQ(r.out.rfind(prefix, 0), 0u) << "'" << r.out << "'";
  std::string rev = r.out.substr(prefix.size());
  ASSERT_GE(rev.size(), 2u) << "'" << r.out << "'";
  ASSERT_EQ(rev.substr(rev.size() - 2), ")\n") << "'" << r.out << "'";
  rev.resize(rev.size() - 2);
  if (rev == "unknown") return;
  if (rev.size() == 18 && rev.substr(12) == "-dirty") rev.resize(12);
  EXPECT_EQ(rev.size(), 12u) << "'" << r.out << "'";
  EXPECT_EQ(rev.find_first_not_of("0123456789abcdef"), std::string::npos) << "'" << r.out << "'";
}

TEST(Version, EveryBinaryPrintsVersionAndRevision) {
  expectVersion(kOnboard, "snbv_onboard");
  expectVersion(kCandump, "snbv_candump");
#if defined(SNBV_SIL_EXE)
  expectVersion(kSil, "snbv_sil");
#endif
}

/// Runs `command` with stderr appended to a fresh file; returns what it wrote there. When
/// `journal` is set, JOURNAL_STREAM names that file's device:inode, as systemd does for a
/// service whose stderr is the journal.
std::string stderrOf(const std::string& command, bool journal, int* status) {
  const std::string path = ::testing::TempDir() + "/stderr.txt";
  std::remove(path.c_str());
  EXPECT_TRUE(writeFile(path, ""));
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0);
  const std::string env =
      journal ? "JOURNAL_STREAM=" + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) + " "
              : std::string("-u JOURNAL_STREAM ");
  *status = run("{ env " + env + command + " 2>>" + path + "; }").status;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SnbvOnboard, ErrorLinesCarryTheJournalPriorityOnlyWhenStderrIsTheJournal) {
  int status = 0;
  const std::string bad = kOnboard + " --config " + kBad + "unknown_key.yaml";
  const std::string journal = stderrOf(bad, true, &status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(journal.rfind("<3>snbv_onboard: invalid configuration: ", 0), 0u) << journal;
  const std::string plain = stderrOf(bad, false, &status);
  EXPECT_EQ(status, 2);
  EXPECT_EQ(plain.rfind("snbv_onboard: invalid configuration: ", 0), 0u) << plain;
}

TEST(SnbvOnboard, RosDomainIdSetsTheDdsDomain) {
  const std::string cfg = " --print-config --config " + kSource + "/config/onboard.yaml";
  const auto r = run("env ROS_DOMAIN_ID=42 " + kOnboard + cfg);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("domain_id: 42"), std::string::npos) << r.out;
  const auto plain = run("env -u ROS_DOMAIN_ID " + kOnboard + cfg);
  EXPECT_NE(plain.out.find("domain_id: 0"), std::string::npos) << plain.out;
}

TEST(SnbvOnboard, BadRosDomainIdIsABadConfiguration) {
  const std::string cfg = " --check --config " + kSource + "/config/onboard.yaml";
  const auto range = run("env ROS_DOMAIN_ID=300 " + kOnboard + cfg);
  EXPECT_EQ(range.status, 2);
  EXPECT_NE(range.out.find(
                "snbv_onboard: invalid configuration: ROS_DOMAIN_ID:2: dds.domain_id: 300 is out of range"),
            std::string::npos)
      << range.out;
  for (const char* bad : {"''", "abc", "-1", "'1\n  enabled: true'", "1.5"}) {
    const auto r = run(std::string("env ROS_DOMAIN_ID=") + bad + " " + kOnboard + cfg);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.out.find("not a domain number (decimal digits, 0..232; it sets dds.domain_id)"),
              std::string::npos)
        << bad << ": " << r.out;
  }
}

#if defined(SNBV_SIL_EXE)
TEST(SnbvSil, ShippedMissionsAreValid) {
  for (const char* m : {"collapsed_room", "kitchen_dining", "kitchen_dining_multi"}) {
    const auto r = run(kSil + " mission --check --mission " + kSource + "/config/missions/" + m + ".yaml");
    EXPECT_EQ(r.status, 0) << m << "\n" << r.out;
    EXPECT_NE(r.out.find("would run:"), std::string::npos) << m;
  }
}

TEST(SnbvSil, OverridesAreValidatedLikeTheFile) {
  const std::string mission = kSource + "/config/missions/collapsed_room.yaml";
  const auto ok = run(kSil + " mission --check --mission " + mission + " --planner rhnbv --seed 7");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("planner   rhnbv"), std::string::npos) << ok.out;
  const auto bad = run(kSil + " mission --check --mission " + mission + " --planner random");
  EXPECT_EQ(bad.status, 64);
  EXPECT_NE(
      bad.out.find(
          "planner: 'random' is not a known choice; allowed: one of: snbv, snbv_random_yaw, rhnbv, frontier"),
      std::string::npos)
      << bad.out;
}

TEST(SnbvSil, TargetMustBeACocoClass) {
  const std::string tmp = ::testing::TempDir() + "/bad_mission.yaml";
  ASSERT_TRUE(writeFile(tmp, "name: x\nscene: collapsed_room\ntargets: [person, fridge]\n"));
  const auto r = run(kSil + " mission --check --mission " + tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bad_mission.yaml:3: targets[1]: 'fridge' is not a known choice"), std::string::npos)
      << r.out;
}

TEST(SnbvSil, FliesAShortMissionAndWritesResults) {
  const std::string out = ::testing::TempDir() + "/sil_results";
  const auto r = run(kSil + " mission --mission " + kSource +
                     "/config/missions/collapsed_room.yaml --duration 20 --out " + out);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("running:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after 20 s simulated"), std::string::npos) << r.out;
  FILE* f = std::fopen((out + "/summary.json").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[4096] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const std::string json(buf, n);
  EXPECT_NE(json.find("\"mission\": \"collapsed_room\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"collisions\": 0"), std::string::npos) << json;
  FILE* csv = std::fopen((out + "/timeseries.csv").c_str(), "r");
  ASSERT_NE(csv, nullptr);
  std::fclose(csv);
}

TEST(SnbvSil, NeedsACommand) {
  EXPECT_EQ(run(kSil).status, 64);
  EXPECT_EQ(run(kSil + " --help").status, 0);
}
#endif  // SNBV_SIL_EXE

// ---- Issue 16: what --check accepts, runs; empty and unbounded inputs are refused. ----

TEST(SnbvOnboard, EmptyDirectoryAndDeviceConfigsAreRefused) {
  const std::string empty = ::testing::TempDir() + "/empty_onboard.yaml";
  const std::string comments = ::testing::TempDir() + "/comments_onboard.yaml";
  ASSERT_TRUE(writeFile(empty, ""));
  ASSERT_TRUE(writeFile(comments, "# a config with nothing in it\n"));
  for (const std::string& f : {empty, comments}) {
    const auto r = run(kOnboard + " --check --config " + f);
    EXPECT_EQ(r.status, 2) << f << "\n" << r.out;  // was 0: ran on built-in defaults
    EXPECT_NE(r.out.find(f + ": holds no settings"), std::string::npos) << r.out;
  }
  for (const std::string& f : {std::string("/dev/null"), std::string("/dev/zero"), ::testing::TempDir()}) {
    const auto r = run(kOnboard + " --check --config " + f);
    EXPECT_EQ(r.status, 2) << f << "\n" << r.out;
    EXPECT_NE(r.out.find("is not a regular file"), std::string::npos) << r.out;
  }
  // The planner file likewise, with or without an onboard file.
  const auto planner = run(kOnboard + " --check --planner " + empty);
  EXPECT_EQ(planner.status, 2) << planner.out;
  const auto both =
      run(kOnboard + " --check --config " + kSource + "/config/sil_onboard.yaml --planner " + comments);
  EXPECT_EQ(both.status, 2) << both.out;
  EXPECT_NE(both.out.find("holds no settings"), std::string::npos) << both.out;
}

TEST(SnbvOnboard, ConfigsThatCannotRunAreRefusedAtCheck) {
  const std::string dir = ::testing::TempDir();
  const std::pair<const char*, const char*> cases[] = {
      {"mapping:\n  pool_blocks: 4194304\n", ":2: mapping.pool_blocks: needs"},
      {"planning:\n  bounds: {min_m: [-1000, -1000, -1000], max_m: [1000, 1000, 1000]}\n",
       ":2: planning.bounds: needs"},
      {"perception:\n  camera: {depth_width_px: 4096, depth_height_px: 4096}\n",
       ":2: perception.camera.depth_width_px: 4096x4096 depth frames exceed"},
      {"service:\n  stall_timeout_s: 10\n  threads:\n    control: {period_s: 5, budget_s: 0.002}\n",
       ":4: service.threads.control.period_s: the control period 5 s is longer than the setpoint period"},
      {"service:\n  state_dir: /dev/null/snbv\n", ":2: service.state_dir: /dev/null/snbv"},
  };
  int i = 0;
  for (const auto& [text, message] : cases) {
    const std::string f = dir + "/cannot_run" + std::to_string(i++) + ".yaml";
    ASSERT_TRUE(writeFile(f, text));
    const auto r = run(kOnboard + " --check --config " + f);
    EXPECT_EQ(r.status, 2) << text << r.out;  // was 0, then bad_alloc, 9 GB, no setpoints or exit 4
    EXPECT_NE(r.out.find(f + message), std::string::npos) << r.out;
  }
}

#if defined(SNBV_SIL_EXE)
TEST(SnbvSil, EmptyMissionAndOnboardFilesAreRefused) {
  const std::string dir = ::testing::TempDir() + "/empty_mission";
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  ASSERT_TRUE(writeFile(dir + "/empty.yaml", ""));
  const auto empty = run(kSil + " mission --check --mission " + dir + "/empty.yaml");
  EXPECT_EQ(empty.status, 2) << empty.out;  // was 0: the default mission
  EXPECT_NE(empty.out.find("holds no settings"), std::string::npos) << empty.out;
  ASSERT_TRUE(writeFile(dir + "/onboard.yaml", "# nothing\n"));
  // The planner file beside it (loaded first) is a good one.
  ASSERT_EQ(std::system(("mkdir -p " + dir + "/planner && cp " + kSource + "/config/planner/snbv.yaml " +
                         dir + "/planner/")
                            .c_str()),
            0);
  ASSERT_TRUE(writeFile(dir + "/m.yaml",
                        "name: x\nscene: collapsed_room\ntargets: [person]\nonboard_config: onboard.yaml\n"));
  const auto onboard = run(kSil + " mission --check --mission " + dir + "/m.yaml");
  EXPECT_EQ(onboard.status, 2) << onboard.out;
  EXPECT_NE(onboard.out.find("onboard.yaml: holds no settings"), std::string::npos) << onboard.out;
}
#endif  // SNBV_SIL_EXE

#if defined(SNBV_SIL_EXE)
TEST(SnbvSil, WorldRefusesANanWait) {
  const std::string mission = kSource + "/config/missions/collapsed_room.yaml";
  for (const char* v : {"nan", "inf", "-1", "5s"}) {
    const auto r = run(kSil + " world --mission " + mission + " --wait-onboard " + v);
    EXPECT_EQ(r.status, 64) << v << "\n" << r.out;
    EXPECT_NE(r.out.find("--wait-onboard: must be a number in [0, 3600] s"), std::string::npos) << r.out;
  }
}
#endif  // SNBV_SIL_EXE

#if defined(SNBV_SIL_EXE)
TEST(SnbvSil, SceneWhoseFlightVolumeCannotBePlannedIsRefused) {
  // A 200 m hall (the largest room a scene may have): the planning grids over its flight volume exceed the
  // memory ceiling.
  const std::string root = ::testing::TempDir() + "/big_scene";
  ASSERT_EQ(std::system(("mkdir -p " + root + "/missions " + root + "/scenes && cp -r " + kSource +
                         "/config/planner " + kSource + "/config/sil_onboard.yaml " + root + "/")
                            .c_str()),
            0);
  ASSERT_TRUE(writeFile(
      root + "/scenes/hall.yaml",
      "name: hall\nroom: {size_m: [200, 200, 3]}\nstart: {position_m: [1, 1, 1.2], yaw_deg: 0}\n"
      "objects:\n  - {name: fridge, class: refrigerator, instance_id: 1, position_m: [3, 3, 0],\n"
      "     parts: [{shape: box, position_m: [0, 0, 0.9], size_m: [0.7, 0.7, 1.8]}]}\n"
      "targets:\n  - {class: refrigerator, instance_id: 1, position_m: [3, 3, 0.9], roi_margin_m: 0.5}\n"));
  ASSERT_TRUE(
      writeFile(root + "/missions/hall.yaml",
                "name: hall\nscene: hall\ntargets: [refrigerator]\nonboard_config: ../sil_onboard.yaml\n"));
  const auto r = run(kSil + " mission --check --mission " + root + "/missions/hall.yaml");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("with the flight volume of"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("planning.bounds: needs"), std::string::npos) << r.out;
}
#endif  // SNBV_SIL_EXE

TEST(SnbvOnboard, BuiltInDefaultsWithAPlannerFileAreCheckedToo) {
  // No onboard file: the planner file's flight bounds still meet the memory rule.
  const std::string planner = ::testing::TempDir() + "/huge_bounds_planner.yaml";
  ASSERT_TRUE(writeFile(planner, "bounds: {min_m: [-1000, -1000, -1000], max_m: [1000, 1000, 1000]}\n"));
  const auto r = run(kOnboard + " --check --planner " + planner);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("built-in defaults + " + planner + ": planning.bounds: needs"), std::string::npos)
      << r.out;
}

// Domain ids that Cyclone would refuse at run time are refused by --check: with DDS Security
// its access control accepts 0..230 only (the OMG DDS-Security documents' domain ids;
// DdsSecurity.CycloneRefusesADomainAbove230WithSecurity shows Cyclone refusing 231), 233 and
// above have no RTPS ports (ROS 2 "About Domain ID": 232 at most), and the local-only camera
// domain cannot be the telemetry domain (Cyclone makes one domain per id and process).
TEST(SnbvOnboard, DdsDomainsCycloneWouldRefuseAreRefusedAtCheck) {
  const std::string dir = ::testing::TempDir();
  const auto secure = [](int domain) {
    return "dds:\n  domain_id: " + std::to_string(domain) +
           "\n  security:\n    enabled: true\n    identity_ca: /etc/snbv/dds/ca.pem\n"
           "    identity_certificate: /etc/snbv/dds/vehicle.pem\n    private_key: /etc/snbv/dds/vehicle.key\n"
           "    permissions_ca: /etc/snbv/dds/ca.pem\n    governance: /etc/snbv/dds/governance.p7s\n"
           "    permissions: /etc/snbv/dds/permissions.p7s\n";
  };
  const auto file = [&](const std::string& name, const std::string& text) {
    const std::string f = dir + "/" + name + ".yaml";
    EXPECT_TRUE(writeFile(f, text.c_str()));
    return f;
  };
  const auto sec231 = run(kOnboard + " --check --config " + file("dds_sec231", secure(231)));
  EXPECT_EQ(sec231.status, 2) << sec231.out;
  EXPECT_NE(
      sec231.out.find("dds.domain_id: domain_id 231 with security enabled: Cyclone's access control accepts "
                      "0..230 only"),
      std::string::npos)
      << sec231.out;
  const std::string sec230 = file("dds_sec230", secure(230));
  EXPECT_EQ(run(kOnboard + " --check --config " + sec230).status, 0);
  const auto env231 = run("env ROS_DOMAIN_ID=231 " + kOnboard + " --check --config " + sec230);
  EXPECT_EQ(env231.status, 2) << env231.out;
  EXPECT_NE(env231.out.find("ROS_DOMAIN_ID:2: dds.domain_id: domain_id 231 with security enabled"),
            std::string::npos)
      << env231.out;
  // Without security Cyclone takes 232 (its ports end at 65471), not 233.
  EXPECT_EQ(run(kOnboard + " --check --config " + file("dds232", "dds:\n  domain_id: 232\n")).status, 0);
  EXPECT_EQ(run(kOnboard + " --check --config " + file("dds233", "dds:\n  domain_id: 233\n")).status, 2);
  // The camera domain is not the telemetry domain, from the file or from ROS_DOMAIN_ID.
  const auto same =
      run(kOnboard + " --check --config " + file("dds_same", "dds:\n  camera_input:\n    domain_id: 0\n"));
  EXPECT_EQ(same.status, 2) << same.out;
  EXPECT_NE(same.out.find("camera_input.domain_id 0 is also dds.domain_id"), std::string::npos) << same.out;
  const auto env1 =
      run("env ROS_DOMAIN_ID=1 " + kOnboard + " --check --config " + kSource + "/config/onboard.yaml");
  EXPECT_EQ(env1.status, 2) << env1.out;
  EXPECT_NE(env1.out.find("camera_input.domain_id 1 is also dds.domain_id"), std::string::npos) << env1.out;
}

// DDS camera frames carry no pose (snbv_msgs/InstanceMasks has none): a configuration that
// would take each frame's own pose over DDS fuses every frame at the identity, so it is refused.
TEST(SnbvOnboard, FramePosesFromTheFrameAreRefusedWithDdsCameraInput) {
  const std::string f = ::testing::TempDir() + "/frame_pose_frame.yaml";
  ASSERT_TRUE(writeFile(f, "service:\n  frame_pose:\n    source: frame\n"));
  const auto r = run(kOnboard + " --check --config " + f);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("service.frame_pose.source 'frame' with DDS camera input"), std::string::npos)
      << r.out;
  const std::string g = ::testing::TempDir() + "/frame_pose_frame_no_dds.yaml";
  ASSERT_TRUE(writeFile(g, "service:\n  frame_pose:\n    source: frame\ndds:\n  enabled: false\n"));
  EXPECT_EQ(run(kOnboard + " --check --config " + g).status, 0);
}
