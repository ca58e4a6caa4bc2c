#pragma once
// Checks of ConsoleMessages that need no server state (docs/protocol.md §6, §8):
// a message a newer console added within version 1, and SensorConfig's
// "unset means unchanged".

#include <string>

#include "net/proto/classmate.pb.h"

namespace classmate::net {

/// The field number of the first member a ConsoleMessage carries that this
/// robot does not know (a newer console's message type), or 0 if it has none.
/// Called when no known member is set.
int UnknownMember(const v1::ConsoleMessage& message);

/// Every stream on at full rate, all five fields set: what a connection starts
/// with, and what a version 1.0 robot (which reads unset as false) reads alike.
v1::SensorConfig DefaultSensorConfig();

/// Applies `update` to `*current`: fields `update` sets replace those of
/// `*current`, unset fields leave them unchanged. A rate that is negative or
/// not finite changes nothing and is returned as the reason; empty on success.
std::string ApplySensorConfig(const v1::SensorConfig& update, v1::SensorConfig* current);

}  // namespace classmate::net
