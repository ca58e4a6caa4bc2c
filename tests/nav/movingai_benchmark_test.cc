// The Moving AI reader, its errors, and A* against the benchmark's optimal
// lengths on the real maps in ../shared/data/planning/movingai.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/io/movingai.h"
#include "engine/nav/astar_planner.h"
#include "engine/nav/movingai_costmap.h"
#include "tests/shared_data.h"

namespace classmate::nav {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = std::string(CLASSMATE_BINARY_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string ErrorOf(void (*read)(const std::string&), const std::string& path) {
  try {
    read(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void ReadMap(const std::string& path) { io::ReadMovingAiMap(path); }

const char kMap[] =
    "type octile\nheight 3\nwidth 4\nmap\n"
    "..@.\n"
    ".T..\n"
    "G.S.\n";

TEST(MovingAi, ReadsAMapAndItsScenarios) {
  const io::MovingAiMap map = io::ReadMovingAiMap(Write("m.map", kMap));
  EXPECT_EQ(map.width, 4);
  EXPECT_EQ(map.height, 3);
  EXPECT_TRUE(map.Passable(0, 0));
  EXPECT_FALSE(map.Passable(2, 0));  // '@'
  EXPECT_FALSE(map.Passable(1, 1));  // 'T'
  EXPECT_TRUE(map.Passable(0, 2));   // 'G'
  EXPECT_FALSE(map.Passable(4, 0));
  // Windows line ends read the same.
  std::string crlf;
  for (char c : std::string(kMap)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(io::ReadMovingAiMap(Write("m_crlf.map", crlf)).passable, map.passable);

  const auto queries = io::ReadMovingAiScenarios(
      Write("m.map.scen", "version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\t5\n\n"), &map);
  ASSERT_EQ(queries.size(), 1u);
  EXPECT_EQ(queries[0].goal_x, 3);
  EXPECT_DOUBLE_EQ(queries[0].optimal_length, 5.0);
  const GridPath path = AStarPlanner().Plan(CostmapFromMovingAi(map), {0, 0}, {3, 2});
  ASSERT_TRUE(path.found());
  // 'T' and '@' forbid every diagonal: down the first column, then along the last row.
  EXPECT_DOUBLE_EQ(path.length, 5.0);
}

TEST(MovingAi, ABadFileIsAClearErrorNamingTheLine) {
  EXPECT_NE(ErrorOf(ReadMap, Write("bad1.map", "type octile\nheight 3\nwidth 4\n..@.\n")).find(":4: expected 'map'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("bad2.map", "type octile\nheight 3\nwidth 4\nmap\n..@.\n.T.\n"))
                .find(":6: row of 3 characters, expected 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("bad3.map", "type octile\nheight 3\nwidth 4\nmap\n..@.\n")).find("file ends at row 1 of 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("bad4.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n")).find("unknown terrain 'x'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("bad5.map", "type octile\nheight 99999999\nwidth 2\nmap\n")).find("outside 1.."),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("bad6.map", "type octile\nheight three\n")).find("expected 'height N'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, Write("empty.map", "")).find("empty file"), std::string::npos);
  EXPECT_NE(ErrorOf(ReadMap, "/nonexistent/x.map").find("cannot open"), std::string::npos);

  const io::MovingAiMap map = io::ReadMovingAiMap(Write("m.map", kMap));
  const auto scen_error = [&](const std::string& name, const std::string& text) {
    try {
      io::ReadMovingAiScenarios(Write(name, text), &map);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(scen_error("s1.scen", "version 2\n").find("expected 'version 1'"), std::string::npos);
  EXPECT_NE(scen_error("s2.scen", "version 1\n0 m.map 4 3 0 0 3\n").find(":2: expected 'bucket map"), std::string::npos);
  EXPECT_NE(scen_error("s3.scen", "version 1\n0 m.map 5 3 0 0 3 2 3.4\n").find("the map is 4 x 3"), std::string::npos);
  EXPECT_NE(scen_error("s4.scen", "version 1\n0 m.map 4 3 2 0 3 2 3.4\n").find("not a passable cell"), std::string::npos);
  EXPECT_NE(scen_error("s5.scen", "version 1\n0 m.map 4 3 0 0 3 2 -1\n").find("negative optimal length"),
            std::string::npos);
}

// Every query of the small maps and every 25th of the 512 x 512 ones: the
// A* path is as short as the benchmark's optimum (its lengths have 8
// significant digits, hence the 1e-4 relative tolerance the issue states).
TEST(MovingAi, AStarFindsTheOptimalLengthOfEveryScenario) {
  for (const char* name : {"arena", "den011d", "Berlin_0_256", "16room_000", "8room_000", "random512-10-0",
                           "maze512-1-0"}) {
    const std::string rel = std::string("planning/movingai/") + name + ".map";
    CLASSMATE_REQUIRE_SHARED_DATA(rel);
    const io::MovingAiMap map = io::ReadMovingAiMap(testing::SharedDataPath(rel));
    const auto queries = io::ReadMovingAiScenarios(testing::SharedDataPath(rel + ".scen"), &map);
    ASSERT_FALSE(queries.empty()) << name;
    const Costmap costmap = CostmapFromMovingAi(map);
    AStarPlanner planner;
    const std::size_t step = map.width * map.height > 100000 ? 25 : 1;
    int checked = 0;
    for (std::size_t k = 0; k < queries.size(); k += step) {
      const io::MovingAiQuery& q = queries[k];
      const GridPath path = planner.Plan(costmap, {q.start_x, q.start_y}, {q.goal_x, q.goal_y});
      ASSERT_TRUE(path.found()) << name << " query " << k;
      EXPECT_LE(path.length, q.optimal_length * 1.0001 + 1e-9) << name << " query " << k;
      EXPECT_GE(path.length, q.optimal_length * 0.9999 - 1e-9) << name << " query " << k;
      ++checked;
    }
    EXPECT_GT(checked, 5) << name;
  }
}

}  // namespace
}  // namespace classmate::nav
