// The service counters are declared once (snbv/service/counters.hpp); everything else
// comes from that table or is checked against it here (issue 20).
#include "snbv/service/counters.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "snbv/service/telemetry.hpp"

namespace snbv {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The rows of the README's counter table: "| `name` | type | status | meaning |".
std::vector<std::vector<std::string>> readmeCounterRows() {
  const std::string text = readFile(std::string(SNBV_SOURCE_DIR) + "/README.md");
  const std::size_t start = text.find("| counter | type | status field | meaning |");
  std::vector<std::vector<std::string>> rows;
  if (start == std::string::npos) return rows;
  std::istringstream in(text.substr(start));
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);  // |---|
  while (std::getline(in, line) && line.rfind("| `", 0) == 0) {
    std::vector<std::string> cells;
    std::size_t at = 2;
    for (int i = 0; i < 3; ++i) {  // the meaning (last) may hold " | " itself
      const std::size_t end = line.find(" | ", at);
      cells.push_back(line.substr(at, end - at));
      at = end + 3;
    }
    cells.push_back(line.substr(at, line.size() - at - 2));
    cells[0] = cells[0].substr(1, cells[0].size() - 2);  // `name`
    rows.push_back(cells);
  }
  return rows;
}

TEST(ServiceCounterTable, ReadmeTableIsTheTable) {
  const auto readme = readmeCounterRows();
  ASSERT_EQ(readme.size(), std::size(kServiceCounterRows)) << "README.md \"Counters\": one row per counter";
  for (std::size_t i = 0; i < readme.size(); ++i) {
    const CounterRow& r = kServiceCounterRows[i];
    EXPECT_EQ(readme[i][0], r.name) << "row " << i;
    EXPECT_EQ(readme[i][1], r.type) << r.name;
    EXPECT_EQ(readme[i][2], r.status) << r.name;
    EXPECT_EQ(readme[i][3], r.meaning) << r.name;
  }
}

/// The counter fields of the IDL's Status_: the uint64 members after link_state.
std::vector<std::string> idlStatusCounterFields() {
  const std::string idl = readFile(std::string(SNBV_SOURCE_DIR) + "/onboard/dds/idl/snbv_ros2.idl");
  const std::size_t start = idl.find("struct Status_ {");
  const std::size_t end = idl.find("};", start);
  std::istringstream in(idl.substr(start, end - start));
  std::vector<std::string> fields;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string type, name;
    words >> type >> name;
    if (type == "uint64" && !name.empty() && name.back() == ';')
      fields.push_back(name.substr(0, name.size() - 1));
  }
  return fields;
}

TEST(ServiceCounterTable, StatusFieldsAreTheIdlsAndEachIsFedByARow) {
  std::set<std::string> named;
  for (const CounterRow& r : kServiceCounterRows) {
    if (std::string(r.status) != "none") named.insert(r.status);
  }
  const auto idl = idlStatusCounterFields();
  ASSERT_FALSE(idl.empty());
  EXPECT_EQ(std::set<std::string>(idl.begin(), idl.end()), named);
}

TEST(ServiceCounterTable, StatusCountersSumTheRowsThatNameThem) {
  ServiceCounterValues c;
  c.frames_integrated = 7;
  c.frames_dropped_full = 1;
  c.frames_dropped_stale = 2;
  c.frames_dropped_no_pose = 4;
  c.frames_pose_gap = 4;  // part of no_pose: not counted twice
  c.plans = 9;
  c.plans_overrun = 3;
  c.plans_hold = 5;  // sent nowhere
  const StatusCounters s = statusCounters(c);
  EXPECT_EQ(s.frames_integrated, 7u);
  EXPECT_EQ(s.frames_dropped, 7u);
  EXPECT_EQ(s.plans, 9u);
  EXPECT_EQ(s.overruns, 3u);
}

TEST(ServiceCounterTable, CellsLoadIntoEveryMember) {
  ServiceCounterCells cells;
  cells.frames_in.store(11);
  cells.map_lock_wait_max_s.store(0.25);
  cells.link_state.store(LinkState::kUp);
  cells.log_dropped.store(5);
  ServiceCounterValues v;
  cells.load(v);
  EXPECT_EQ(v.frames_in, 11u);
  EXPECT_EQ(v.map_lock_wait_max_s, 0.25);
  EXPECT_EQ(v.link_state, LinkState::kUp);
  EXPECT_EQ(v.log_dropped, 5u);
}

TEST(ServiceCounterTable, LogLinesHoldEveryRowInOrderAndFitTheRecord) {
  ServiceCounterValues c;
  c.frames_in = 123;
  c.clock_offset_s = -0.0125;
  c.link_state = LinkState::kHolding;
  std::string all;
  std::size_t next = 0;
  char line[LogRecord::kTextChars];
  int lines = 0;
  while (const std::size_t n = formatCounters(c, &next, line, sizeof line)) {
    ASSERT_LT(n, sizeof line);
    EXPECT_EQ(std::string(line).size(), n);
    all += (all.empty() ? "" : ", ") + std::string(line);
    ASSERT_LT(++lines, 64);
  }
  EXPECT_EQ(next, std::size(kServiceCounterRows));
  EXPECT_GT(lines, 1);  // 52 rows do not fit one record
  std::size_t at = 0;
  for (const CounterRow& r : kServiceCounterRows) {
    const std::size_t found = all.find(std::string(r.name) + " ", at);
    ASSERT_NE(found, std::string::npos) << r.name;
    at = found;
  }
  EXPECT_NE(all.find("frames_in 123,"), std::string::npos) << all;
  EXPECT_NE(all.find("clock_offset_s -0.0125,"), std::string::npos) << all;
  EXPECT_NE(all.find("link_state holding,"), std::string::npos) << all;
}

TEST(ServiceCounterTable, TinyBufferStillAdvances) {
  ServiceCounterValues c;
  std::size_t next = 0;
  char line[8];
  std::size_t calls = 0;
  while (formatCounters(c, &next, line, sizeof line) > 0) ++calls;
  EXPECT_EQ(next, std::size(kServiceCounterRows));
  EXPECT_EQ(calls, std::size(kServiceCounterRows));  // one cut pair per call
}

}  // namespace
}  // namespace snbv
