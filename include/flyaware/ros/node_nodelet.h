// The project's nodes as nodelets: a node class constructed from (nh, pnh) runs unchanged in a
// nodelet manager. FLYAWARE_NODE(Class, Id, "name", threads) ends each node's file: compiled
// into the node's executable it is main(); compiled into libflyaware_nodelets (with
// FLYAWARE_NODELET defined) it exports flyaware/<name> as a nodelet instead.
#pragma once

#include "flyaware/ros/node_main.h"

#ifdef FLYAWARE_NODELET
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace flyaware {

/// Runs Node in a nodelet manager: on the nodelet's own single-threaded callback queue (or, for
/// a node of several threads, the multi-threaded one). Bad configuration fails the load, with
/// the message.
template <typename Node, int Threads>
class NodeNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle nh = Threads > 1 ? getMTNodeHandle() : getNodeHandle();
    ros::NodeHandle pnh = Threads > 1 ? getMTPrivateNodeHandle() : getPrivateNodeHandle();
    try {
      node_ = std::make_unique<Node>(nh, pnh);
    } catch (const ConfigError& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
  std::unique_ptr<Node> node_;
};

}  // namespace flyaware

#define FLYAWARE_NODE(Class, Id, name, threads)                 \
  namespace flyaware::nodelets {                                \
  class Id : public ::flyaware::NodeNodelet<Class, threads> {}; \
  }                                                             \
  PLUGINLIB_EXPORT_CLASS(flyaware::nodelets::Id, nodelet::Nodelet)
#else
#define FLYAWARE_NODE(Class, Id, name, threads)                   \
  int main(int argc, char** argv) {                               \
    return ::flyaware::runNode<Class>(argc, argv, name, threads); \
  }
#endif
