// The records of a worldsim journal (worldsim --journal FILE), on top of
// common/journal/journal.h's CRC-checked record file, and their byte codec
// (common/journal/byte_codec.h, little-endian; floats and doubles keep
// their exact bits, so a decoded record is bit-identical to the encoded one).
//
// A worldsim journal is one kHeaderRecord (the MatchHeader: which match it
// is, so a resume with other options is refused), then one kTickRecord per
// tick in order: tick -1 (the prelude), 0, 1, ..., each a TickInputs
// (worldsim/journal/tick_inputs.h says which tick a record stands for).
//
// Tick record payload (version 1):
//   i32 tick | u8 flags (0) | u8 command mask (bit id: robot id answered)
//   | u8 answered mask | u8 absent mask | u8 mask of robots with misses > 0,
//   then u32 misses for each of them
//   | u16 control count, then per control: u32 seq, i32 tick, u8 kind,
//     u16 robot_id, f64 x, y, heading, u8 active, u32 game_revision
//   | per answered robot (id order): its WireCommand, packed by CommandCodec.
// A WireCommand is u8 walk_type, then its 67 floats (the 5 x 12 leg joints
// frame by frame, then forward, left, turn, step period, head tilt, pan,
// mouth), each stored as the difference of its bit pattern from a
// reference value's (mod 2^32, zigzagged so small differences either way
// are small numbers), which the decoder computes too: for a leg joint the
// cubic extrapolation of the same joint's four frames before it (across
// the robot's previous journaled command), for any other value the same
// value of that previous command (all zero before the first). Of each
// difference its low 0, 1, 2 or 4 bytes are stored (a 2-bit code per
// value; the 67 codes come first, 4 to a byte). The leg joints follow
// smooth trajectories, so a walking robot's 60 joints take about 1.6 bytes
// each; a standing robot's differences are 0 (figures: docs/performance.md,
// "Journal and replay").
//
// Thread-safety: plain functions; a CommandCodec belongs to one journal
// (its writer or its reader) and one thread.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/core/status.h"
#include "common/journal/byte_codec.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/journal/tick_inputs.h"

namespace legged::worldsim {

inline constexpr uint8_t kHeaderRecord = 1;
inline constexpr uint8_t kTickRecord = 2;
inline constexpr uint32_t kJournalFormatVersion = 2;

// Everything besides the tick inputs that the world's state and its frames
// depend on. config_hash fingerprints field.yaml and robot.yaml.
struct MatchHeader {
  uint32_t version = kJournalFormatVersion;
  uint64_t seed = 1;
  std::string camera_mode = "image";
  bool legs = true;
  int robots = 6;
  ImageCameraDef image_camera;
  uint64_t config_hash = 0;
};

std::string encode_header(const MatchHeader& header);
// Errors: "journal header: ..." when the payload is not a header.
Expected<MatchHeader> decode_header(const std::string& payload);
// The first difference between the journal's header and this run's, as
// "seed 3 in the journal, 4 here"; empty when they are the same match.
std::string header_mismatch(const MatchHeader& journal, const MatchHeader& run);

// The per-robot reference values of the command packing: each robot's
// previous journaled command. The writer and the reader of one journal
// keep one each and feed it every record in order, so they stay equal.
class CommandCodec {
 public:
  // Appends the packed command to `out`.
  void encode(int wire_id, const WireCommand& command, std::string* out);
  // False when the bytes run out.
  bool decode(int wire_id, journal::ByteReader* in, WireCommand* command);

 private:
  std::array<WireCommand, kMaxRobots> last_{};
};

// Encodes `inputs` (advancing `codec`). inputs.tick must be in -1..2^31-1.
std::string encode_tick(const TickInputs& inputs, CommandCodec* codec);
// Decodes a tick record's payload (advancing `codec`). Errors: "tick
// record: ..." when it is malformed.
Status decode_tick(const std::string& payload, CommandCodec* codec, TickInputs* inputs);

}  // namespace legged::worldsim
