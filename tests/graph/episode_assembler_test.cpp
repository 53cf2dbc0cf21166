// EpisodeAssembler: finished episodes rebuilt from /usv/episode events, as the logger
// and the recording checks see them.
#include "usv/graph/episode_assembler.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace usv::graph {
namespace {

namespace outcome = usv_msgs::msg::EpisodeEvent_Constants;

// An episode from (1,1) to (4,1); `cell` is where the USV is after `step`.
usv_msgs::msg::EpisodeEvent event(std::uint32_t episode, std::uint32_t step, core::Cell cell,
                                  std::uint8_t result = outcome::RUNNING) {
  usv_msgs::msg::EpisodeEvent e;
  e.episode(episode);
  e.step(step);
  e.cell_x(cell.x);
  e.cell_y(cell.y);
  e.outcome(result);
  e.start_x(1);
  e.start_y(1);
  e.goal_x(4);
  e.goal_y(1);
  e.episode_return(-0.5 * (step + 1));
  e.path_length_m(10.0 * (step + 1));
  return e;
}

TEST(EpisodeAssembler, ReturnsNothingUntilTheEpisodeEndsThenTheWholePath) {
  EpisodeAssembler assembler;
  EXPECT_FALSE(assembler.add(event(0, 0, {2, 1})).has_value());
  EXPECT_FALSE(assembler.add(event(0, 1, {3, 1})).has_value());
  const auto done = assembler.add(event(0, 2, {4, 1}, outcome::GOAL));
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->index, 0);
  EXPECT_EQ(done->outcome, core::Outcome::kGoal);
  EXPECT_EQ(done->steps, 3);
  EXPECT_EQ(done->start, (core::Cell{1, 1}));
  EXPECT_EQ(done->goal, (core::Cell{4, 1}));
  EXPECT_EQ(done->path, (std::vector<core::Cell>{{1, 1}, {2, 1}, {3, 1}, {4, 1}}));
  EXPECT_DOUBLE_EQ(done->episode_return, -1.5);
  EXPECT_DOUBLE_EQ(done->path_length_m, 30.0);
  EXPECT_EQ(assembler.gaps(), 0);
}

TEST(EpisodeAssembler, ABlockedFinalMoveLeavesTheUsvWhereItWas) {
  for (const std::uint8_t blocked : {outcome::COLLISION, outcome::OUT_OF_BOUNDS}) {
    EpisodeAssembler assembler;
    assembler.add(event(3, 0, {2, 1}));
    const auto done = assembler.add(event(3, 1, {2, 2}, blocked));
    ASSERT_TRUE(done.has_value());
    EXPECT_EQ(done->path, (std::vector<core::Cell>{{1, 1}, {2, 1}})) << int(blocked);
    EXPECT_EQ(static_cast<int>(done->outcome), blocked);
  }
}

TEST(EpisodeAssembler, AStepLimitEndsTheEpisodeWithItsLastCell) {
  EpisodeAssembler assembler;
  const auto done = assembler.add(event(0, 0, {2, 1}, outcome::TIMEOUT));
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->outcome, core::Outcome::kTimeout);
  EXPECT_EQ(done->path, (std::vector<core::Cell>{{1, 1}, {2, 1}}));
}

TEST(EpisodeAssembler, KeepsInterleavedEpisodesApart) {
  EpisodeAssembler assembler;
  assembler.add(event(0, 0, {2, 1}));
  assembler.add(event(1, 0, {1, 2}));
  const auto second = assembler.add(event(1, 1, {1, 3}, outcome::TIMEOUT));
  const auto first = assembler.add(event(0, 1, {3, 1}, outcome::TIMEOUT));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->path, (std::vector<core::Cell>{{1, 1}, {2, 1}, {3, 1}}));
  EXPECT_EQ(second->path, (std::vector<core::Cell>{{1, 1}, {1, 2}, {1, 3}}));
  EXPECT_EQ(assembler.gaps(), 0);
}

TEST(EpisodeAssembler, CountsMissingAndRepeatedSteps) {
  EpisodeAssembler assembler;
  assembler.add(event(0, 0, {2, 1}));
  assembler.add(event(0, 2, {3, 1}));  // step 1 lost
  EXPECT_EQ(assembler.gaps(), 1);
  assembler.add(event(0, 2, {3, 1}));  // step 2 again
  EXPECT_EQ(assembler.gaps(), 2);
  EpisodeAssembler late;
  late.add(event(5, 4, {2, 1}));  // joined mid-episode: steps 0-3 never seen
  EXPECT_EQ(late.gaps(), 1);
}

}  // namespace
}  // namespace usv::graph
