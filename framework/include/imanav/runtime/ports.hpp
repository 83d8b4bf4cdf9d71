#pragma once
// Declared, typed ports of a node.
#include <string>
#include <vector>

#include "imanav/runtime/messages.hpp"

namespace imanav {

enum class PortDirection { Input, Output };

struct PortSpec {
  std::string name;
  PortDirection direction = PortDirection::Input;
  MessageType type = MessageType::Imu;
  // Input: accepts any number of connections (fan-in), each its own channel.
  // Output: an array of channels addressed as `port[k]` (e.g. one per IMU).
  bool multi = false;
  bool required = true;  // inputs only: must be connected
  std::string doc;
  // Inputs only: carries feedback from downstream (e.g. the fused solution
  // that re-centres a mechanization). Connections into it may close a loop;
  // a message stamped t is delivered after the node's inputs stamped <= t
  // that caused it and before its inputs stamped > t. A node must not emit
  // while it handles a feedback input (executors raise a RuntimeFault).
  bool feedback = false;
  // Outputs only: the name of an input port this output answers (e.g. the
  // joint filter's `feedback` answers `gnss`: it re-centres the array after
  // a fix). While Node::owesAnswer(port) is false, the node emits nothing
  // on this port until it takes its next message on that input, and then
  // nothing stamped before that message; so the executors tell the port's
  // consumers, in advance, that nothing comes before the next such message,
  // instead of making them wait for the node epoch by epoch (a loop closed
  // through the port no longer runs in lockstep between answers).
  std::string answers{};

  static PortSpec input(std::string name, MessageType type, std::string doc, bool required = true) {
    return {std::move(name), PortDirection::Input, type, false, required, std::move(doc)};
  }
  static PortSpec inputs(std::string name, MessageType type, std::string doc, bool required = true) {
    return {std::move(name), PortDirection::Input, type, true, required, std::move(doc)};
  }
  static PortSpec feedbackInput(std::string name, MessageType type, std::string doc, bool required = false) {
    PortSpec p{std::move(name), PortDirection::Input, type, false, required, std::move(doc)};
    p.feedback = true;
    return p;
  }
  static PortSpec output(std::string name, MessageType type, std::string doc) {
    return {std::move(name), PortDirection::Output, type, false, false, std::move(doc)};
  }
  static PortSpec outputs(std::string name, MessageType type, std::string doc) {
    return {std::move(name), PortDirection::Output, type, true, false, std::move(doc)};
  }
  // This output answers input `input` (see `answers`).
  PortSpec answering(std::string input) && {
    answers = std::move(input);
    return std::move(*this);
  }
};

using PortList = std::vector<PortSpec>;

}  // namespace imanav
