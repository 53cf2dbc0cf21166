// config/foxglove/usv.json, the Foxglove layout for our recordings: every panel the layout
// places is configured, and every topic and field it names is one the graph publishes, with the
// type the panel needs (a renamed topic or field would leave a panel empty without an error).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "usv/bag/idl_schemas.hpp"
#include "usv/dds/qos.hpp"
#include "usv/dds/topic_names.hpp"

namespace {

namespace topics = usv::dds::topics;

nlohmann::json layout() {
  std::ifstream in(std::string(USV_SOURCE_DIR) + "/config/foxglove/usv.json");
  return nlohmann::json::parse(in);
}

// ROS topic name -> ROS type, as the graph publishes them.
const std::map<std::string, std::string>& graph_topics() {
  static const std::map<std::string, std::string> t = {
      {usv::dds::ros_topic_name(topics::kChart), "nav_msgs/msg/OccupancyGrid"},
      {usv::dds::ros_topic_name(topics::kPlan), "nav_msgs/msg/Path"},
      {usv::dds::ros_topic_name(topics::kBelief), "nav_msgs/msg/OccupancyGrid"},
      {usv::dds::ros_topic_name(topics::kGoal), "geometry_msgs/msg/PoseStamped"},
      {usv::dds::ros_topic_name(topics::kFix), "sensor_msgs/msg/NavSatFix"},
      {usv::dds::ros_topic_name(topics::kEpisode), "usv_msgs/msg/EpisodeEvent"},
      {usv::dds::ros_topic_name(topics::kState), "usv_msgs/msg/UsvState"}};
  return t;
}

void collect_panels(const nlohmann::json& node, std::set<std::string>& out) {
  if (node.is_string()) {
    out.insert(node.get<std::string>());
  } else {
    collect_panels(node.at("first"), out);
    collect_panels(node.at("second"), out);
  }
}

TEST(FoxgloveLayout, ConfiguresEveryPanelItPlaces) {
  const auto l = layout();
  std::set<std::string> placed;
  collect_panels(l.at("layout"), placed);
  EXPECT_EQ(placed, (std::set<std::string>{"3D!usv_chart", "map!usv_fix", "Plot!usv_reward",
                                           "RawMessages!usv_events"}));
  for (const auto& id : placed) EXPECT_TRUE(l.at("configById").contains(id)) << id;
}

TEST(FoxgloveLayout, ShowsTheChartPathAndFixUnderTheTopicsTheGraphPublishes) {
  const auto config = layout().at("configById");
  const auto& t = graph_topics();
  for (const auto& [topic, settings] : config.at("3D!usv_chart").at("topics").items()) {
    ASSERT_TRUE(t.count(topic)) << topic;
    EXPECT_TRUE(settings.at("visible").get<bool>()) << topic;
  }
  EXPECT_EQ(t.at("/usv/chart"), "nav_msgs/msg/OccupancyGrid");
  EXPECT_TRUE(config.at("3D!usv_chart").at("topics").contains("/usv/chart"));
  EXPECT_TRUE(config.at("3D!usv_chart").at("topics").contains("/usv/plan"));
  // The planner's belief (usv_planner_node --publish-belief true) over the chart.
  EXPECT_TRUE(config.at("3D!usv_chart").at("topics").contains("/usv/belief"));
  EXPECT_EQ(t.at("/usv/belief"), "nav_msgs/msg/OccupancyGrid");
  const std::string follow = config.at("map!usv_fix").at("followTopic");
  ASSERT_TRUE(t.count(follow));
  EXPECT_EQ(t.at(follow), "sensor_msgs/msg/NavSatFix");  // the Map panel draws NavSatFix only
  EXPECT_EQ(config.at("RawMessages!usv_events").at("topicPath"), "/usv/episode");
}

// Each plotted path "/topic.field" names a field of that topic's message.
TEST(FoxgloveLayout, PlotsFieldsThatTheEpisodeEventHas) {
  const auto config = layout().at("configById");
  const auto& paths = config.at("Plot!usv_reward").at("paths");
  ASSERT_GE(paths.size(), 2u);
  for (const auto& p : paths) {
    const std::string value = p.at("value");
    const std::string topic = value.substr(0, value.find('.'));
    const std::string field = value.substr(value.find('.') + 1);
    ASSERT_TRUE(graph_topics().count(topic)) << value;
    const auto text = usv::bag::ros2msg_text(graph_topics().at(topic));
    ASSERT_TRUE(text.has_value());
    const bool has = text->find(" " + field + "\n") != std::string::npos ||
                     text->find(" " + field + "  #") != std::string::npos;
    EXPECT_TRUE(has) << value << " in\n" << *text;
  }
}

}  // namespace
