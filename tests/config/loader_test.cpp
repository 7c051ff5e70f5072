#include "snbv/config/loader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "snbv/common/bounded_file.hpp"
#include "snbv/onboard_config/onboard_config.hpp"
#include "snbv/service/config_schema.hpp"

namespace {

enum class Mode { kFast, kSafe };

struct Inner {
  double gain = 1.0;
  int count = 3;
};

struct Item {
  std::string name = "x";
  double weight_kg = 1.0;
};

struct Sample {
  double speed_mps = 0.8;
  int retries = 2;
  bool enabled = false;
  std::string label = "default";
  Mode mode = Mode::kSafe;
  std::array<double, 3> position_m{0.0, 0.0, 1.0};
  std::vector<std::string> tags{"a"};
  Inner inner;
  std::vector<Item> items;
};

const snbv::config::TypedSection<Inner>& innerSchema() {
  static const auto schema = [] {
    snbv::config::TypedSection<Inner> s("inner", "nested");
    s.add("gain", &Inner::gain).range(0.0, 10.0);
    s.add("count", &Inner::count).range(1, 5);
    return s;
  }();
  return schema;
}

const snbv::config::TypedSection<Item>& itemSchema() {
  static const auto schema = [] {
    snbv::config::TypedSection<Item> s("item", "an item");
    s.add("name", &Item::name).items(1, 8);
    s.add("weight_kg", &Item::weight_kg).range(0.0, 100.0).unit("kg");
    return s;
  }();
  return schema;
}

const snbv::config::TypedSection<Sample>& sampleSchema() {
  static const auto schema = [] {
    snbv::config::TypedSection<Sample> s("sample", "test schema");
    s.add("speed_mps", &Sample::speed_mps).range(0.0, 2.0).unit("m/s").doc("speed");
    s.add("retries", &Sample::retries).range(0, 10);
    s.add("enabled", &Sample::enabled);
    s.add("label", &Sample::label).items(1, 16);
    s.addChoice("mode", &Sample::mode, {{"fast", Mode::kFast}, {"safe", Mode::kSafe}});
    s.add("position_m", &Sample::position_m).range(-10.0, 10.0).unit("m");
    s.add("tags", &Sample::tags).items(0, 3).oneOf({"a", "b", "c"});
    s.addSection("inner", &Sample::inner, innerSchema());
    s.addSectionList("items", &Sample::items, itemSchema());
    s.addCheck("retries", "retries at most 5 when enabled", [](const Sample& x) {
      return x.enabled && x.retries > 5 ? std::string("too many retries while enabled") : std::string();
    });
    return s;
  }();
  return schema;
}

snbv::config::ConfigError loadError(const std::string& text) {
  auto r = snbv::config::loadText(text, "test.yaml", sampleSchema());
  EXPECT_FALSE(r.hasValue()) << "expected an error for:\n" << text;
  return r ? snbv::config::ConfigError{} : r.error();
}

}  // namespace

using snbv::config::ErrorKind;

TEST(ConfigLoader, AbsentKeysKeepDefaults) {
  auto r = snbv::config::loadText("", "empty.yaml", sampleSchema());
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_DOUBLE_EQ(r->speed_mps, 0.8);
  EXPECT_EQ(r->retries, 2);
  EXPECT_EQ(r->mode, Mode::kSafe);
}

TEST(ConfigLoader, ReadsEveryKind) {
  auto r = snbv::config::loadText(
      "speed_mps: 1.5\nretries: 4\nenabled: true\nlabel: \"hello\"\nmode: fast\n"
      "position_m: [1, -2.5, 3e0]\ntags: [b, c]\ninner: {gain: 2.5, count: 5}\n"
      "items:\n  - {name: box, weight_kg: 2}\n  - name: ball\n",
      "t.yaml", sampleSchema());
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_DOUBLE_EQ(r->speed_mps, 1.5);
  EXPECT_EQ(r->retries, 4);
  EXPECT_TRUE(r->enabled);
  EXPECT_EQ(r->label, "hello");
  EXPECT_EQ(r->mode, Mode::kFast);
  EXPECT_EQ(r->position_m, (std::array<double, 3>{1.0, -2.5, 3.0}));
  EXPECT_EQ(r->tags, (std::vector<std::string>{"b", "c"}));
  EXPECT_DOUBLE_EQ(r->inner.gain, 2.5);
  EXPECT_EQ(r->inner.count, 5);
  ASSERT_EQ(r->items.size(), 2u);
  EXPECT_EQ(r->items[0].name, "box");
  EXPECT_DOUBLE_EQ(r->items[0].weight_kg, 2.0);
  EXPECT_EQ(r->items[1].name, "ball");
  EXPECT_DOUBLE_EQ(r->items[1].weight_kg, 1.0);  // element default
}

TEST(ConfigLoader, UnknownKeyNamesLineKeyAndAllowedKeys) {
  const auto e = loadError("speed_mps: 1.0\n\ninner:\n  gian: 2\n");
  EXPECT_EQ(e.kind, ErrorKind::kUnknownKey);
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.key, "inner.gian");
  EXPECT_EQ(
      e.message(),
      "test.yaml:4: inner.gian: unknown key (did you mean 'gain'?); allowed: keys of 'inner': gain, count");
}

TEST(ConfigLoader, WrongTypeIsReported) {
  const auto e = loadError("retries: lots\n");
  EXPECT_EQ(e.kind, ErrorKind::kWrongType);
  EXPECT_EQ(e.line, 1);
  EXPECT_EQ(e.message(), "test.yaml:1: retries: 'lots' is not an integer; allowed: an integer in [0, 10]");
}

TEST(ConfigLoader, QuotedNumberIsAString) {
  EXPECT_EQ(loadError("speed_mps: \"1.0\"\n").kind, ErrorKind::kWrongType);
}

TEST(ConfigLoader, FractionIsNotAnInteger) {
  EXPECT_EQ(loadError("retries: 2.5\n").kind, ErrorKind::kWrongType);
}

TEST(ConfigLoader, BooleanMustBeTrueOrFalse) {
  const auto e = loadError("enabled: yes\n");
  EXPECT_EQ(e.kind, ErrorKind::kWrongType);
  EXPECT_EQ(e.allowed, "true or false");
}

TEST(ConfigLoader, OutOfRangeNamesTheRangeAndUnit) {
  const auto e = loadError("speed_mps: 2.5\n");
  EXPECT_EQ(e.kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(e.message(), "test.yaml:1: speed_mps: 2.5 is out of range; allowed: a number in [0, 2] m/s");
}

TEST(ConfigLoader, NanAndInfinityAreOutOfRange) {
  EXPECT_EQ(loadError("speed_mps: .nan\n").kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(loadError("speed_mps: .inf\n").kind, ErrorKind::kOutOfRange);
}

TEST(ConfigLoader, DuplicateKeyNamesBothLines) {
  const auto e = loadError("retries: 1\nspeed_mps: 1\nretries: 3\n");
  EXPECT_EQ(e.kind, ErrorKind::kDuplicateKey);
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.message(),
            "test.yaml:3: retries: duplicate key (first given at line 1); allowed: each key at most once");
}

TEST(ConfigLoader, DuplicateKeyInNestedSection) {
  const auto e = loadError("inner:\n  gain: 1\n  gain: 2\n");
  EXPECT_EQ(e.kind, ErrorKind::kDuplicateKey);
  EXPECT_EQ(e.key, "inner.gain");
}

TEST(ConfigLoader, UnknownChoice) {
  const auto e = loadError("mode: turbo\n");
  EXPECT_EQ(e.kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(e.allowed, "one of: fast, safe");
}

TEST(ConfigLoader, ArrayLengthAndElements) {
  EXPECT_EQ(loadError("position_m: [1, 2]\n").kind, ErrorKind::kOutOfRange);
  const auto e = loadError("position_m: [1, 2, 30]\n");
  EXPECT_EQ(e.kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(e.key, "position_m[2]");
  EXPECT_EQ(loadError("position_m: 1\n").kind, ErrorKind::kWrongType);
}

TEST(ConfigLoader, StringListChoices) {
  const auto e = loadError("tags: [a, z]\n");
  EXPECT_EQ(e.key, "tags[1]");
  EXPECT_EQ(loadError("tags: [a, b, c, a]\n").kind, ErrorKind::kOutOfRange);
}

TEST(ConfigLoader, SectionListElementsAreValidated) {
  const auto e = loadError("items:\n  - {name: ok}\n  - {name: ok, colour: red}\n");
  EXPECT_EQ(e.kind, ErrorKind::kUnknownKey);
  EXPECT_EQ(e.key, "items[1].colour");
  EXPECT_EQ(e.line, 3);
}

TEST(ConfigLoader, SectionMustBeAMap) {
  EXPECT_EQ(loadError("inner: 5\n").kind, ErrorKind::kWrongType);
  EXPECT_EQ(loadError("- a\n- b\n").kind, ErrorKind::kWrongType);
}

TEST(ConfigLoader, EmptyValueIsAnError) {
  const auto e = loadError("speed_mps:\n");
  EXPECT_EQ(e.kind, ErrorKind::kWrongType);
  EXPECT_NE(e.problem.find("no value"), std::string::npos);
}

TEST(ConfigLoader, SyntaxErrorHasALine) {
  const auto e = loadError("inner:\n  gain: [1, 2\n");
  EXPECT_EQ(e.kind, ErrorKind::kSyntax);
  EXPECT_GT(e.line, 0);
}

TEST(ConfigLoader, CrossKeyCheck) {
  const auto e = loadError("enabled: true\nretries: 7\n");
  EXPECT_EQ(e.kind, ErrorKind::kOutOfRange);
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.message(),
            "test.yaml:2: retries: too many retries while enabled; allowed: retries at most 5 when enabled");
}

TEST(ConfigLoader, MissingFile) {
  auto r = snbv::config::loadFile("no/such/file.yaml", sampleSchema());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::kMissingFile);
  EXPECT_EQ(r.error().message(),
            "no/such/file.yaml: cannot open config file (No such file or directory); allowed: a readable "
            "YAML file");
}

TEST(ConfigLoader, FailedLoadLeavesDefaultsOfTypedFrontEnd) {
  auto r = snbv::config::loadText("speed_mps: 9\n", "t.yaml", sampleSchema());
  EXPECT_FALSE(r);
}

TEST(ConfigLoader, DumpRoundTrips) {
  Sample s;
  s.speed_mps = 1.25;
  s.mode = Mode::kFast;
  s.items = {{"box", 3.0}};
  const std::string yaml = snbv::config::dumpYaml(sampleSchema(), &s);
  auto r = snbv::config::loadText(yaml, "dump.yaml", sampleSchema());
  ASSERT_TRUE(r) << r.error().message() << "\n" << yaml;
  EXPECT_DOUBLE_EQ(r->speed_mps, 1.25);
  EXPECT_EQ(r->mode, Mode::kFast);
  ASSERT_EQ(r->items.size(), 1u);
  EXPECT_EQ(r->items[0].name, "box");
  EXPECT_EQ(snbv::config::dumpYaml(sampleSchema(), &r.value()), yaml);
}

// Found by fuzz.config_mission: a string holding a quote (or a backslash, a control
// character) was printed between quotes as it was, so --print-config's output did not load.
TEST(ConfigLoader, DumpQuotesStringsSoTheyLoadBack) {
  for (const std::string label : {"a\"b: c", "back\\slash", "tab\there", "\"", "x\x01\x7f", "caf\xc3\xa9"}) {
    Sample s;
    s.label = label;
    const std::string yaml = snbv::config::dumpYaml(sampleSchema(), &s);
    auto r = snbv::config::loadText(yaml, "dump.yaml", sampleSchema());
    ASSERT_TRUE(r) << r.error().message() << "\n" << yaml;
    EXPECT_EQ(r->label, label);
    EXPECT_EQ(snbv::config::dumpYaml(sampleSchema(), &r.value()), yaml);
  }
}

// Issue 16: 10 000 levels of "[" (or "{a: ") were reported as "bad file". No stack
// overflow (yaml-cpp stops at its depth limit); the message says what is wrong.
TEST(ConfigLoader, DeepNestingIsASyntaxErrorThatSaysSo) {
  for (const std::string open : {"[", "{a: ", "- "}) {
    std::string text;
    for (int i = 0; i < 10000; ++i) text += open;
    auto r = snbv::config::loadText(text, "deep.yaml", sampleSchema());
    ASSERT_FALSE(r) << open;
    EXPECT_EQ(r.error().kind, ErrorKind::kSyntax) << r.error().message();
    // yaml-cpp's limit (its DepthGuard; 500 levels in 0.7.0's document parser).
    EXPECT_NE(r.error().message().find(": nested deeper than "), std::string::npos) << r.error().message();
    EXPECT_NE(r.error().message().find(" levels of lists or maps"), std::string::npos) << r.error().message();
  }
}

// Found by fuzz.config_onboard: ",isst k#" (9 bytes) made `snbv_onboard --check` hang
// for ever, allocating: yaml-cpp 0.7's LoadAll loops on a "," it never consumes
// (jbeder/yaml-cpp#1040). Now a syntax error, and two documents are still told apart.
TEST(ConfigLoader, StrayCommaIsASyntaxErrorNotAHang) {
  for (const std::string text : {",isst k#\n", ",", "\n,\n", ",a: 1\n"}) {
    auto r = snbv::config::loadText(text, "comma.yaml", sampleSchema());
    ASSERT_FALSE(r) << text;
    EXPECT_EQ(r.error().kind, ErrorKind::kSyntax) << r.error().message();
    EXPECT_NE(r.error().message().find("YAML syntax error"), std::string::npos) << r.error().message();
  }
  auto two = snbv::config::loadText("retries: 1\n---\nretries: 2\n", "two.yaml", sampleSchema());
  ASSERT_FALSE(two);
  EXPECT_EQ(two.error().message(),
            "two.yaml:2: more than one YAML document; allowed: one document per config file");
  auto one = snbv::config::loadText("---\nretries: 3\n...\n", "one.yaml", sampleSchema());
  ASSERT_TRUE(one) << one.error().message();
  EXPECT_EQ(one->retries, 3);
}

// The real onboard schema: its defaults round-trip, and the shipped file loads.
TEST(OnboardSchema, DefaultsDumpAndReload) {
  const snbv::OnboardConfig defaults{};
  const std::string yaml = snbv::config::dumpYaml(snbv::onboardSchema(), &defaults);
  auto r = snbv::config::loadText(yaml, "defaults.yaml", snbv::onboardSchema());
  ASSERT_TRUE(r) << r.error().message() << "\n" << yaml;
  EXPECT_EQ(snbv::config::dumpYaml(snbv::onboardSchema(), &r.value()), yaml);
}

TEST(OnboardSchema, EveryLeafKeyHasAMeaning) {
  std::vector<std::string> missing;
  std::vector<const snbv::config::Section*> stack{&snbv::onboardSchema()};
  while (!stack.empty()) {
    const auto* s = stack.back();
    stack.pop_back();
    for (const auto& e : s->entries()) {
      if (e.child) {
        stack.push_back(e.child);
      } else if (e.help.empty()) {
        missing.push_back(s->name() + "." + e.key);
      }
    }
  }
  EXPECT_TRUE(missing.empty()) << "keys without doc: " << missing.front();
}

// ---- Inputs are bounded (issue 16): refused before parsing, with file and reason. ----

namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/loader_" + name;
}

void writeText(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

snbv::config::ConfigError fileError(const std::string& path) {
  auto r = snbv::config::loadFile(path, sampleSchema());
  EXPECT_FALSE(r.hasValue()) << path;
  return r ? snbv::config::ConfigError{} : r.error();
}

}  // namespace

TEST(ConfigLoader, EmptyAndCommentOnlyFilesAreErrors) {
  writeText(tempPath("empty.yaml"), "");
  writeText(tempPath("comments.yaml"), "# nothing here\n\n   # still nothing\n");
  writeText(tempPath("null.yaml"), "~\n");
  for (const char* name : {"empty.yaml", "comments.yaml", "null.yaml"}) {
    const auto e = fileError(tempPath(name));
    EXPECT_EQ(e.kind, ErrorKind::kEmpty) << name;
    EXPECT_NE(e.message().find("holds no settings"), std::string::npos) << e.message();
  }
  // Text in memory (command-line overrides) may be empty.
  EXPECT_TRUE(snbv::config::loadText("", "command line", sampleSchema()));
}

TEST(ConfigLoader, NonRegularFilesAreRefusedBeforeReading) {
  EXPECT_EQ(fileError("/dev/zero").kind, ErrorKind::kBadFile);
  EXPECT_NE(fileError("/dev/zero").message().find("not a regular file (a character device)"),
            std::string::npos);
  EXPECT_EQ(fileError("/dev/null").kind, ErrorKind::kBadFile);
  EXPECT_NE(fileError(::testing::TempDir()).message().find("a directory"), std::string::npos);
  // A FIFO without a writer: refused at once (it used to block the loader forever).
  const std::string fifo = tempPath("fifo.yaml");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto e = fileError(fifo);
  EXPECT_EQ(e.kind, ErrorKind::kBadFile);
  EXPECT_NE(e.message().find("a FIFO"), std::string::npos) << e.message();
  ::unlink(fifo.c_str());
}

TEST(ConfigLoader, FilesAboveTheLimitAreRefusedBeforeParsing) {
  const std::string path = tempPath("big.yaml");
  std::string text = "speed_mps: 1.0\n";
  text.resize(snbv::kMaxConfigFileBytes + 1, '#');
  writeText(path, text);
  const auto e = fileError(path);
  EXPECT_EQ(e.kind, ErrorKind::kBadFile);
  EXPECT_NE(e.message().find("above the limit of " + std::to_string(snbv::kMaxConfigFileBytes)),
            std::string::npos)
      << e.message();
  text.resize(snbv::kMaxConfigFileBytes, '#');  // at the limit: read
  writeText(path, text);
  EXPECT_TRUE(snbv::config::loadFile(path, sampleSchema()));
}

TEST(ConfigLoader, TaggedStringIsNoNumber) {
  EXPECT_EQ(loadError("retries: !!str 5\n").kind, ErrorKind::kWrongType);
  EXPECT_EQ(loadError("speed_mps: !!str 1.0\n").kind, ErrorKind::kWrongType);
  EXPECT_EQ(loadError("enabled: !!str true\n").kind, ErrorKind::kWrongType);
  auto r = snbv::config::loadText("retries: !!int 5\n", "t.yaml", sampleSchema());
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_EQ(r->retries, 5);
}

// Issue 16: a planner file's `kind` was silently overridden by the onboard file's
// `planning.kind`, flying one planner with another's constants. Now an error naming both
// files; the same kind, or none, in the onboard file loads.
TEST(OnboardConfigFiles, OnboardFileCannotChangeThePlannerFilesKind) {
  const std::string planner = tempPath("planner_rhnbv.yaml");
  writeText(planner, "kind: rhnbv\nrrt:\n  max_nodes: 100\n");
  const std::string other = tempPath("onboard_frontier.yaml");
  writeText(other, "planning:\n  kind: frontier\n");
  auto r = snbv::loadOnboardConfig(other, planner);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().key, "planning.kind");
  EXPECT_EQ(r.error().kind, ErrorKind::kOutOfRange);
  EXPECT_NE(r.error().message().find(other + ": planning.kind: differs from the kind of the planner file " +
                                     planner),
            std::string::npos)
      << r.error().message();

  const std::string same = tempPath("onboard_rhnbv.yaml");
  writeText(same, "planning:\n  kind: rhnbv\n  rrt:\n    max_nodes: 200\n");
  auto s = snbv::loadOnboardConfig(same, planner);
  ASSERT_TRUE(s) << s.error().message();
  EXPECT_EQ(s->planning.kind, snbv::PlannerKind::kRhNbv);
  EXPECT_EQ(s->planning.rrt.max_nodes, 200);  // other planner constants still override
  // Without a planner file the onboard file chooses.
  auto alone = snbv::loadOnboardConfig(other, "");
  ASSERT_TRUE(alone) << alone.error().message();
  EXPECT_EQ(alone->planning.kind, snbv::PlannerKind::kFrontier);
}
