#pragma once
// Payload encodings of the session chunks (docs/sessions.md). Encode*
// appends to a ByteWriter; Decode* returns false on a malformed payload.

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/io/byte_buffer.h"

namespace classmate::io {

void EncodeState(const WorldState& s, ByteWriter* w);
void EncodeOdometry(const OdometryReading& o, ByteWriter* w);
/// `truth` may be null (live data): a flag byte says whether truth follows.
void EncodeScan(const LaserScan& scan, const ScanTruth* truth, ByteWriter* w);
void EncodeRgbd(const RgbdFrame& frame, const FrameTruth* truth, ByteWriter* w);
void EncodeCommand(const VelocityCommand& c, ByteWriter* w);

bool DecodeState(ByteReader* r, WorldState* s);
bool DecodeOdometry(ByteReader* r, OdometryReading* o);
bool DecodeScan(ByteReader* r, LaserScan* scan, ScanTruth* truth, bool* has_truth);
bool DecodeRgbd(ByteReader* r, RgbdFrame* frame, FrameTruth* truth, bool* has_truth);
bool DecodeCommand(ByteReader* r, VelocityCommand* c);

}  // namespace classmate::io
