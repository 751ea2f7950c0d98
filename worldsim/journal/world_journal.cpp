#include "worldsim/journal/world_journal.h"

namespace legged::worldsim {

Expected<std::unique_ptr<WorldJournalWriter>> WorldJournalWriter::create(const std::string& path,
                                                                         const MatchHeader& header) {
  auto file = journal::Writer::create(path);
  if (!file) return file.status();
  (*file)->append(kHeaderRecord, encode_header(header));
  if (Status s = (*file)->flush(); !s.ok()) return s;
  return std::unique_ptr<WorldJournalWriter>(new WorldJournalWriter(std::move(*file), CommandCodec()));
}

Expected<std::unique_ptr<WorldJournalWriter>> WorldJournalWriter::append_to(const std::string& path,
                                                                            const journal::Contents& contents,
                                                                            const CommandCodec& codec) {
  auto file = journal::Writer::open_for_append(path, contents);
  if (!file) return file.status();
  return std::unique_ptr<WorldJournalWriter>(new WorldJournalWriter(std::move(*file), codec));
}

Status WorldJournalWriter::write(const TickInputs& inputs) {
  file_->append(kTickRecord, encode_tick(inputs, &codec_));
  return file_->flush();
}

Expected<ReplayedJournal> replay_journal(const std::string& path, const journal::Contents& contents,
                                         const MatchHeader& run, World* world,
                                         const std::function<void(const World&, const TickInputs&)>& before_tick) {
  const auto& records = contents.records;
  if (records.empty() || records.front().type != kHeaderRecord) {
    return Status::Error(path + ": not a worldsim journal (no header record)");
  }
  auto header = decode_header(records.front().payload);
  if (!header) return Status::Error(path + ": " + header.status().message());
  if (const std::string why = header_mismatch(*header, run); !why.empty()) {
    return Status::Error(path + ": written for another match: " + why);
  }
  if (world->tick() != 0) return Status::Error(path + ": replay needs a fresh world");
  ReplayedJournal out;
  out.header = *header;
  TickInputs inputs;
  for (size_t i = 1; i < records.size(); ++i) {
    const journal::Record& r = records[i];
    if (r.type != kTickRecord) {
      return Status::Error(path + ": record " + std::to_string(i) + " has unknown type " + std::to_string(r.type));
    }
    if (Status s = decode_tick(r.payload, &out.codec, &inputs); !s.ok()) {
      return Status::Error(path + ": " + s.message());
    }
    const int64_t expected = out.last_tick ? *out.last_tick + 1 : -1;
    if (inputs.tick != expected) {
      return Status::Error(path + ": record for tick " + std::to_string(inputs.tick) + " where tick " +
                           std::to_string(expected) + " was due");
    }
    if (out.state.ended) {
      return Status::Error(path + ": record for tick " + std::to_string(inputs.tick) + " after the match's end");
    }
    if (before_tick && inputs.tick >= 0) before_tick(*world, inputs);
    apply_tick(inputs, world, &out.state);
    out.last_tick = inputs.tick;
    ++out.tick_records;
  }
  return out;
}

}  // namespace legged::worldsim
