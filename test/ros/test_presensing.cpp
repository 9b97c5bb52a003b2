// The presensing node in the loop: a hovering vehicle's rendered RGB-D frames, a prompt on the
// ~presense service, the prior from physical_prior_server; the estimate against the simulator's
// truth, its markers and its tf frame, and a prompt that matches nothing; the camera dropped
// between requests (~release_camera_when_idle) and taken again for the next.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "flyaware/ObjectEstimate.h"
#include "flyaware/Presense.h"
#include "wait_for.h"

namespace {

using flyaware::test::waitFor;

// Whether the master lists `node` among the subscribers of `topic`.
bool subscribes(const std::string& node, const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, true))
    return false;
  XmlRpc::XmlRpcValue& subscribers = payload[1];
  for (int i = 0; i < subscribers.size(); ++i) {
    if (static_cast<std::string>(subscribers[i][0]) != topic)
      continue;
    for (int j = 0; j < subscribers[i][1].size(); ++j)
      if (static_cast<std::string>(subscribers[i][1][j]) == node)
        return true;
  }
  return false;
}

TEST(PresensingTest, EstimatesTheCoffeeCanFromAPrompt) {
  ros::NodeHandle nh;
  sensor_msgs::ImageConstPtr depth;
  geometry_msgs::PoseStampedConstPtr truth;
  flyaware::ObjectEstimateConstPtr published;
  visualization_msgs::MarkerArrayConstPtr markers;
  ros::Subscriber s1 =
      nh.subscribe<sensor_msgs::Image>("camera/aligned_depth_to_color/image_raw", 2,
                                       [&](const sensor_msgs::ImageConstPtr& m) { depth = m; });
  ros::Subscriber s2 = nh.subscribe<geometry_msgs::PoseStamped>(
      "ground_truth/object_pose", 2,
      [&](const geometry_msgs::PoseStampedConstPtr& m) { truth = m; });
  ros::Subscriber s3 = nh.subscribe<flyaware::ObjectEstimate>(
      "object_estimate", 2, [&](const flyaware::ObjectEstimateConstPtr& m) { published = m; });
  ros::Subscriber s4 = nh.subscribe<visualization_msgs::MarkerArray>(
      "object_markers", 2, [&](const visualization_msgs::MarkerArrayConstPtr& m) { markers = m; });
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);

  // Hovering and settled, with frames coming.
  ASSERT_TRUE(waitFor([&] { return depth && depth->header.stamp.toSec() > 2.0 && truth; }, 180.0));
  ASSERT_TRUE(ros::service::waitForService("presensing/presense", ros::Duration(60.0)));
  ASSERT_TRUE(ros::service::waitForService("estimate_physical_prior", ros::Duration(60.0)));

  // Until its first answer presensing holds the camera.
  const std::string color = "/camera/color/image_raw";
  const std::string aligned = "/camera/aligned_depth_to_color/image_raw";
  EXPECT_TRUE(subscribes("/presensing", color));
  EXPECT_TRUE(subscribes("/presensing", aligned));

  flyaware::Presense srv;
  srv.request.prompt = "the red can of coffee beans";
  ASSERT_TRUE(ros::service::call("presensing/presense", srv));
  const flyaware::ObjectEstimate& e = srv.response.estimate;
  ASSERT_TRUE(e.found) << e.reason;
  EXPECT_EQ(e.header.frame_id, "camera_color_optical_frame");
  EXPECT_EQ(e.shape, "cylinder");
  // The coffee can: 0.083 m diameter, 0.12 m tall, 219 g (objects.yaml).
  EXPECT_NEAR(e.size.x, 0.083, 0.01);
  EXPECT_NEAR(e.size.y, 0.083, 0.01);
  EXPECT_NEAR(e.size.z, 0.12, 0.012);
  EXPECT_NEAR(e.mass_kg, 0.219, 0.25 * 0.219);
  EXPECT_GT(e.mass_stddev_kg, 0.0);
  EXPECT_EQ(e.prior_source, "knowledge_base");
  EXPECT_GT(e.inertia_kg_m2[0], 0.0);
  EXPECT_GT(e.confidence, 0.5);

  // Published (latched), with its markers and the tf frame `object` in world at the truth.
  ASSERT_TRUE(waitFor([&] { return published && markers; }, 30.0));
  EXPECT_TRUE(published->found);
  ASSERT_EQ(markers->markers.size(), 4u);  // clear, box, CoM, label
  EXPECT_EQ(markers->markers[1].type, visualization_msgs::Marker::CYLINDER);
  EXPECT_NE(markers->markers[3].text.find("cylinder"), std::string::npos);
  geometry_msgs::TransformStamped t;
  ASSERT_TRUE(waitFor(
      [&] {
        try {
          t = tf.lookupTransform("world", "object", ros::Time(0));
          return true;
        } catch (const tf2::TransformException&) {
          return false;
        }
      },
      30.0));
  const double dx = t.transform.translation.x - truth->pose.position.x;
  const double dy = t.transform.translation.y - truth->pose.position.y;
  const double dz = t.transform.translation.z - truth->pose.position.z;
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.03)
      << "object at " << t.transform.translation.x << " " << t.transform.translation.y << " "
      << t.transform.translation.z;

  // Idle: presensing has let go of the camera (the simulator renders for this test alone).
  EXPECT_TRUE(waitFor(
      [&] { return !subscribes("/presensing", color) && !subscribes("/presensing", aligned); },
      30.0));

  // The next request takes it again and is answered from a frame that came after it (the old
  // frames were dropped with the camera: without a new one it would answer "no RGB-D frame").
  ASSERT_TRUE(ros::service::call("presensing/presense", srv));
  EXPECT_TRUE(srv.response.estimate.found) << srv.response.estimate.reason;
  EXPECT_NEAR(srv.response.estimate.size.z, 0.12, 0.012);
  EXPECT_TRUE(waitFor([&] { return !subscribes("/presensing", color); }, 30.0));

  // Nothing matching: found false with a reason, no box made up.
  srv.request.prompt = "the green ball";
  ASSERT_TRUE(ros::service::call("presensing/presense", srv));
  EXPECT_FALSE(srv.response.estimate.found);
  EXPECT_FALSE(srv.response.estimate.reason.empty());
  EXPECT_EQ(srv.response.estimate.mass_kg, 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_presensing");
  return RUN_ALL_TESTS();
}
