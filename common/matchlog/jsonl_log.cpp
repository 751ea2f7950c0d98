#include "common/matchlog/jsonl_log.h"

#include <utility>

namespace legged::matchlog {

using nlohmann::json;

namespace {

// The tick a JSON-lines record belongs to: its body's (log_record.h).
int64_t body_tick(RecordKind kind, const json& body) {
  const json* tick = nullptr;
  if (kind == RecordKind::kGameState) {
    if (body.contains("game") && body["game"].is_object() && body["game"].contains("tick"))
      tick = &body["game"]["tick"];
  } else if (body.contains("tick")) {
    tick = &body["tick"];
  }
  return tick && tick->is_number_integer() ? tick->get<int64_t>() : 0;
}

}  // namespace

JsonLinesWriter::JsonLinesWriter(std::string path) : path_(std::move(path)) {}

JsonLinesWriter::~JsonLinesWriter() {
  if (!closed_) close();
}

Expected<std::unique_ptr<LogWriter>> JsonLinesWriter::create(const std::string& path) {
  std::unique_ptr<JsonLinesWriter> w(new JsonLinesWriter(path));
  w->out_.open(path, std::ios::binary | std::ios::trunc);
  if (!w->out_) return Status::Error("--log: cannot write " + path);
  return std::unique_ptr<LogWriter>(std::move(w));
}

Status JsonLinesWriter::write(const LogRecord& record) {
  if (closed_) return Status::Error("--log: " + path_ + ": written after close");
  json line = json::object();
  line["kind"] = record_kind_name(record.kind);
  for (const auto& [key, value] : record.body.items()) line[key] = value;
  out_ << line.dump() << '\n';
  if (!out_) return Status::Error("--log: cannot write " + path_);
  return Status::Ok();
}

Status JsonLinesWriter::close() {
  if (closed_) return Status::Ok();
  closed_ = true;
  out_.close();
  if (out_.fail()) return Status::Error("--log: cannot write " + path_);
  return Status::Ok();
}

Expected<std::vector<LogRecord>> read_json_lines_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot read");
  std::vector<LogRecord> records;
  std::string text;
  int64_t line_no = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty()) continue;
    const std::string where = path + ": line " + std::to_string(line_no);
    json line = json::parse(text, nullptr, false);
    if (line.is_discarded() || !line.is_object()) return Status::Error(where + ": not a JSON object");
    if (!line.contains("kind") || !line["kind"].is_string()) return Status::Error(where + ": no \"kind\"");
    const auto kind = record_kind_from_name(line["kind"].get<std::string>());
    if (!kind) return Status::Error(where + ": unknown kind \"" + line["kind"].get<std::string>() + "\"");
    line.erase("kind");
    LogRecord r;
    r.kind = *kind;
    r.tick = body_tick(*kind, line);
    r.body = std::move(line);
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace legged::matchlog
