// The page's static files: which request paths name a file of the web
// directory, and the file's content type.
//
// REQUIRES: a decoded request path (civetweb's local_uri_raw).
// PROVIDES: check_request_path(): kBadRequest for a ".." segment (or a
//           path not starting with "/"), else kOk; static_file_name():
//           "index.html" for "/", the name for "/NAME" when NAME is made of
//           [A-Za-z0-9._-] and has no leading dot, else nullopt (no
//           subdirectories, nothing hidden); content_type_for(): by the
//           extension (html, js, css, png, svg, json), else
//           application/octet-stream; read_static_file(): the bytes, or
//           nullopt when it is not a regular file.
// Thread-safe (no state).
#pragma once

#include <optional>
#include <string>

namespace legged::launch::view {

enum class PathCheck { kOk, kBadRequest };

PathCheck check_request_path(const std::string& path);
std::optional<std::string> static_file_name(const std::string& path);
std::string content_type_for(const std::string& file_name);
std::optional<std::string> read_static_file(const std::string& web_dir, const std::string& file_name);

// The web directory of the build: view-web/ in `executable_dir`, the
// directory of the running `legged`.
std::string default_web_dir(const std::string& executable_dir);

}  // namespace legged::launch::view
