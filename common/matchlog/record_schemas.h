// The JSON Schema of each record kind's body (log_record.h lists the
// shapes): what an MCAP log's Schema records carry (encoding "jsonschema"),
// so that a generic reader (Foxglove, @mcap/core) knows every field, its
// type and its unit. Pure; the returned values are fresh copies.
#pragma once

#include <nlohmann/json.hpp>

#include "common/matchlog/log_record.h"

namespace legged::matchlog {

// The schema's name in the log: "legged.matchlog.<kind name>".
std::string record_schema_name(RecordKind kind);

// A JSON Schema (draft-07) object for the body of `kind`.
nlohmann::json record_schema(RecordKind kind);

}  // namespace legged::matchlog
