#include "launch/view/static_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>


namespace legged::launch::view {

PathCheck check_request_path(const std::string& path) {
  if (path.empty() || path[0] != '/') return PathCheck::kBadRequest;
  size_t start = 1;
  while (start <= path.size()) {
    size_t end = path.find_first_of("/\\", start);
    if (end == std::string::npos) end = path.size();
    if (path.compare(start, end - start, "..") == 0) return PathCheck::kBadRequest;
    start = end + 1;
  }
  return PathCheck::kOk;
}

std::optional<std::string> static_file_name(const std::string& path) {
  if (path == "/") return std::string("index.html");
  if (path.size() < 2 || path[0] != '/' || path[1] == '.') return std::nullopt;
  const std::string name = path.substr(1);
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) return std::nullopt;
  }
  return name;
}

std::string content_type_for(const std::string& file_name) {
  const std::string ext = std::filesystem::path(file_name).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".json") return "application/json";
  return "application/octet-stream";
}

std::optional<std::string> read_static_file(const std::string& web_dir, const std::string& file_name) {
  const std::filesystem::path p = std::filesystem::path(web_dir) / file_name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string default_web_dir(const std::string& executable_dir) { return executable_dir + "/view-web"; }

}  // namespace legged::launch::view
