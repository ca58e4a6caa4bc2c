#include "engine/io/session_writer.h"

#include "engine/io/session_codec.h"

namespace classmate::io {

SessionWriter::SessionWriter(std::string path, const std::string& meta_json, int compression)
    : file_(std::move(path), kSessionFile), compression_(compression) {
  scratch_.bytes().assign(meta_json.begin(), meta_json.end());
  Write(SessionChunk::kMeta, false);
}

void SessionWriter::Write(SessionChunk type, bool compress) {
  file_.Write(static_cast<std::uint32_t>(type), scratch_.bytes(), compress ? compression_ : 0);
  ++counts_[FourCcName(static_cast<std::uint32_t>(type))];
  scratch_.bytes().clear();
}

void SessionWriter::WriteState(const WorldState& state) {
  EncodeState(state, &scratch_);
  last_stamp_ = state.stamp;
  Write(SessionChunk::kState, false);
}

void SessionWriter::WriteOdometry(const OdometryReading& odom) {
  EncodeOdometry(odom, &scratch_);
  last_stamp_ = odom.stamp;
  Write(SessionChunk::kOdom, false);
}

void SessionWriter::WriteScan(const LaserScan& scan, const ScanTruth* truth) {
  EncodeScan(scan, truth, &scratch_);
  last_stamp_ = scan.stamp;
  Write(SessionChunk::kScan, true);
}

void SessionWriter::WriteRgbd(const RgbdFrame& frame, const FrameTruth* truth) {
  EncodeRgbd(frame, truth, &scratch_);
  last_stamp_ = frame.stamp;
  Write(SessionChunk::kRgbd, true);
}

void SessionWriter::WriteCommand(const VelocityCommand& command) {
  // Commands do not advance last_stamp: END's stamp is the last reading's.
  EncodeCommand(command, &scratch_);
  Write(SessionChunk::kCommand, false);
}

void SessionWriter::Finish() {
  scratch_.bytes().clear();  // in case a failed write left a payload behind
  scratch_.Put(last_stamp_);
  scratch_.Put(file_.chunks_written());  // chunks before END, META included
  Write(SessionChunk::kEnd, false);
  file_.Finish();
}

}  // namespace classmate::io
