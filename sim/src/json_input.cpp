#include "s2sim/sim/json_input.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/sim/input_error.h>

namespace s2sim::json_input {
namespace {

std::string type_name(const nlohmann::json& v) {
  return std::string(v.type_name());
}

// The location ("initial.vx", "[2].poses[0][1]") the parser had reached when `text` failed to
// parse, found by re-parsing with an event callback. Only runs on the error path.
std::string path_at_parse_error(const std::string& text) {
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  std::vector<Frame> stack;
  const auto element_done = [&] {
    if (stack.empty()) return;
    if (stack.back().array) {
      ++stack.back().index;
    } else {
      stack.back().key.clear();
    }
  };
  using Event = nlohmann::json::parse_event_t;
  try {
    [[maybe_unused]] const nlohmann::json ignored =
        nlohmann::json::parse(text, [&](int, Event event, nlohmann::json& parsed) {
          switch (event) {
            case Event::object_start:
              stack.push_back({false, 0, {}});
              break;
            case Event::array_start:
              stack.push_back({true, 0, {}});
              break;
            case Event::object_end:
            case Event::array_end:
              if (!stack.empty()) stack.pop_back();
              element_done();
              break;
            case Event::key:
              if (!stack.empty()) stack.back().key = parsed.get<std::string>();
              break;
            case Event::value:
              element_done();
              break;
          }
          return true;
        });
  } catch (const nlohmann::json::exception&) {
  }
  std::string path;
  for (const Frame& f : stack) {
    if (f.array) {
      path.append("[").append(std::to_string(f.index)).append("]");
    } else if (!f.key.empty()) {
      if (!path.empty()) path += ".";
      path += f.key;
    }
  }
  return path;
}

// nlohmann's message without its "[json.exception.<id>] " tag and "parse error at line L,
// column C: " prefix, which repeat what the caller reports.
std::string exception_detail(const std::string& what) {
  std::string detail = what;
  if (!detail.empty() && detail.front() == '[') {
    const std::size_t tag_end = detail.find("] ");
    if (tag_end != std::string::npos) detail = detail.substr(tag_end + 2);
  }
  if (detail.rfind("parse error", 0) == 0) {
    const std::size_t column = detail.find("column ");
    const std::size_t colon = detail.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) detail = detail.substr(colon + 2);
  }
  return detail;
}

}  // namespace

bool has_field(const nlohmann::json& object, std::string_view key) {
  return object.is_object() && object.contains(key);
}

const nlohmann::json& field(const nlohmann::json& object, std::string_view key,
                            const std::string& path) {
  if (!object.is_object()) {
    throw InputError(path + ": expected an object, got " + type_name(object));
  }
  const auto it = object.find(key);
  if (it == object.end()) {
    throw InputError((path.empty() ? "" : path + ".") + std::string(key) + ": missing field");
  }
  return *it;
}

double finite_number(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number()) {
    // nlohmann rejects the non-standard tokens NaN/Infinity, so writers that want them emit
    // strings; name those as non-finite rather than merely "not a number".
    if (value.is_string()) {
      const std::string text = value.get<std::string>();
      const bool non_finite_word =
          text.find("nan") != std::string::npos || text.find("NaN") != std::string::npos ||
          text.find("inf") != std::string::npos || text.find("Inf") != std::string::npos;
      throw InputError(path + ": expected " + (non_finite_word ? "a finite number" : "a number") +
                       ", got the string \"" + text + "\"");
    }
    throw InputError(path + ": expected a number, got " + type_name(value));
  }
  const double d = value.get<double>();
  if (!std::isfinite(d)) throw InputError(path + ": value is not finite");
  return d;
}

std::string string_value(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) throw InputError(path + ": expected a string, got " + type_name(value));
  return value.get<std::string>();
}

const nlohmann::json& array_value(const nlohmann::json& value, const std::string& path) {
  if (!value.is_array()) throw InputError(path + ": expected an array, got " + type_name(value));
  return value;
}

std::vector<double> finite_numbers(const nlohmann::json& value, const std::string& path,
                                   std::size_t expected_size) {
  array_value(value, path);
  if (value.size() != expected_size) {
    throw InputError(path + ": expected " + std::to_string(expected_size) + " numbers, got " +
                     std::to_string(value.size()));
  }
  std::vector<double> out;
  out.reserve(expected_size);
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(finite_number(value[i], path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

sim::Pose2 pose_triplet(const nlohmann::json& value, const std::string& path) {
  const auto v = finite_numbers(value, path, 3);
  return {v[0], v[1], v[2]};
}

std::vector<sim::Pose2> pose_list(const nlohmann::json& value, const std::string& path) {
  array_value(value, path);
  std::vector<sim::Pose2> poses;
  poses.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    poses.push_back(pose_triplet(value[i], path + "[" + std::to_string(i) + "]"));
  }
  return poses;
}

namespace {

std::string read_whole_file(const std::string& file_path) {
  std::ifstream in(file_path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

nlohmann::json parse_file(const std::string& file_path) {
  std::ifstream in(file_path, std::ios::binary);
  if (!in) throw InputError(file_path + ": cannot open file: " + std::strerror(errno));
  // Parsed straight from the stream: a copy of the text beside the tree (twice, through a
  // stringstream) more than doubled the peak memory of big files. Only the error path reads the
  // text again, to say where the parser stopped.
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string text = read_whole_file(file_path);
    // Translate the byte offset into a line and column a person can jump to.
    std::size_t line = 1, column = 1;
    const std::size_t limit = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < limit; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const std::string where = path_at_parse_error(text);
    throw InputError(file_path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": invalid JSON" + (where.empty() ? "" : " at " + where) + ": " +
                     exception_detail(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // E.g. a number beyond double range ("1e999"), reported without a position.
    const std::string where = path_at_parse_error(read_whole_file(file_path));
    throw InputError(file_path + ": invalid JSON" + (where.empty() ? "" : " at " + where) + ": " +
                     exception_detail(e.what()));
  }
}

}  // namespace s2sim::json_input
