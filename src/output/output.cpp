// Output: atomic files, CSV, JSON (interfaces/output.md).
#include "output/output.hpp"

#include "contracts/contracts.hpp"
#include "output/shortest.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ostream>
#include <system_error>

#include <unistd.h>

namespace flexb::out {

std::string format_double(const double x) {
  if (!std::isfinite(x)) {
    return format_value(x);  // "nan", "inf", "-inf"
  }
  std::array<char, detail::kShortestMax> buffer{};
  return {buffer.data(), detail::write_shortest(buffer.data(), x)};
}

// ---- AtomicFile -----------------------------------------------------------------------------

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  const std::filesystem::path dir = target_.parent_path();
  std::error_code ec;
  if (!dir.empty()) {
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      throw OutputError("cannot create directory " + dir.string() + ": " + ec.message());
    }
  }
  // Built by appending: GCC 12 at -O2 reports a false -Wrestrict for "." + std::string&&
  // (a known false positive of GCC 12, fixed in GCC 13), which broke the release build.
  std::string name = ".";
  name += target_.filename().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  temporary_ = dir / name;
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    throw OutputError("cannot create " + temporary_.string() + " (for " + target_.string() +
                      ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    stream_.close();
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);  // best effort: nothing left under a final name
  }
}

void AtomicFile::commit() {
  FLEXB_ASSERT(!committed_);
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) {
    throw OutputError("writing " + target_.string() + " failed (disk full or I/O error)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) {
    throw OutputError("cannot rename " + temporary_.string() + " to " + target_.string() + ": " +
                      ec.message());
  }
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

namespace {

/// The pid of a temporary "<prefix><digits>", or 0 when the name is not one.
pid_t temporary_pid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) {
    return 0;
  }
  pid_t pid = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100'000'000) {
      return 0;
    }
    pid = static_cast<pid_t>(pid * 10 + (name[i] - '0'));
  }
  return pid;
}

bool is_running(const pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

void remove_file(const std::filesystem::path& path, std::vector<std::filesystem::path>& removed) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec))) {
    return;  // absent, a directory or a link: not a file a command wrote
  }
  if (!std::filesystem::remove(path, ec) || ec) {
    throw OutputError("cannot remove the earlier " + path.string() + ": " + ec.message());
  }
  removed.push_back(path);
}

}  // namespace

std::vector<std::filesystem::path> clear_outputs(const std::filesystem::path& dir,
                                                 const std::vector<std::string>& names) {
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return removed;
  }
  for (const std::string& name : names) {
    remove_file(dir / name, removed);
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    for (const std::string& name : names) {
      const pid_t pid = temporary_pid(file, "." + name + ".tmp-");
      if (pid > 0 && pid != ::getpid() && !is_running(pid)) {
        remove_file(entry.path(), removed);
      }
    }
  }
  return removed;
}

// ---- CSV ------------------------------------------------------------------------------------

std::size_t CsvCell::max_length() const noexcept {
  if (std::holds_alternative<double>(value_)) {
    return detail::kShortestMax;
  }
  if (std::holds_alternative<std::int64_t>(value_)) {
    return kCountMax;
  }
  return 2 * std::get<std::string_view>(value_).size() + 2;  // every char a quote, quoted
}

char* CsvCell::write_to(char* p) const {
  if (const auto* x = std::get_if<double>(&value_)) {
    // no "nan" or "inf" in a file a user parses: an empty cell; else as format_double writes it
    return std::isfinite(*x) ? detail::write_shortest(p, *x) : p;
  }
  if (const auto* n = std::get_if<std::int64_t>(&value_)) {
    return std::to_chars(p, p + kCountMax, *n).ptr;  // every digit of a count
  }
  const std::string_view s = std::get<std::string_view>(value_);
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
    std::memcpy(p, s.data(), s.size());
    return p + s.size();
  }
  *p++ = '"';
  for (const char ch : s) {
    if (ch == '"') {
      *p++ = '"';
    }
    *p++ = ch;
  }
  *p++ = '"';
  return p;
}

void CsvCell::append(std::string& line) const {
  const std::size_t used = line.size();
  line.resize(used + max_length());
  line.resize(static_cast<std::size_t>(write_to(line.data() + used) - line.data()));
}

void CsvCell::write(std::ostream& out) const {
  std::string text;
  append(text);
  out << text;
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string> columns)
    : out_(out), columns_(std::move(columns)) {
  require(!columns_.empty(), "CsvWriter", "columns.size()", 0.0, "at least one column");
  std::vector<CsvCell> header;
  header.reserve(columns_.size());
  for (const std::string& c : columns_) {
    header.emplace_back(std::string_view(c));
  }
  write_line(header);
}

void CsvWriter::write_line(const std::span<const CsvCell> cells) {
  std::size_t need = 0;  // each cell and the comma or newline after it
  for (const CsvCell& cell : cells) {
    need += cell.max_length() + 1;
  }
  if (need > line_.size()) {  // grows to the longest row, then never again
    line_.resize(need);
  }
  char* const first = line_.data();
  char* p = first;
  for (const CsvCell& cell : cells) {
    p = cell.write_to(p);
    *p++ = ',';
  }
  p[-1] = '\n';  // in place of the last comma (a row has at least one cell)
  out_.write(first, static_cast<std::streamsize>(p - first));
}

void CsvWriter::row(const std::span<const CsvCell> cells) {
  if (cells.size() != columns_.size()) {  // (the message built only on failure)
    require(false, "CsvWriter::row", "cells.size()", static_cast<double>(cells.size()),
            "the number of columns, " + std::to_string(columns_.size()));
  }
  write_line(cells);
  ++rows_;
}

// ---- JSON -----------------------------------------------------------------------------------

std::string json_quote(const std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20U) {
          std::array<char, 8> esc{};
          (void)std::snprintf(esc.data(), esc.size(), "\\u%04x",
                              static_cast<unsigned>(static_cast<unsigned char>(ch)));
          out += esc.data();
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

Json Json::numbers(const std::span<const double> xs) {
  Array a;
  a.reserve(xs.size());
  for (const double x : xs) {
    a.emplace_back(x);
  }
  return {std::move(a)};
}

Json Json::strings(const std::span<const std::string> xs) {
  Array a;
  a.reserve(xs.size());
  for (const auto& x : xs) {
    a.emplace_back(x);
  }
  return {std::move(a)};
}

Json& Json::set(std::string key, Json value) {
  if (std::holds_alternative<std::nullptr_t>(value_)) {
    value_ = Object{};
  }
  auto* object = std::get_if<Object>(&value_);
  require(object != nullptr, "Json::set", "this", 0.0, "a JSON object (or null)");
  object->emplace_back(std::move(key), std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  if (std::holds_alternative<std::nullptr_t>(value_)) {
    value_ = Array{};
  }
  auto* array = std::get_if<Array>(&value_);
  require(array != nullptr, "Json::push", "this", 0.0, "a JSON array (or null)");
  array->push_back(std::move(value));
  return *this;
}

std::string Json::dump(const int indent) const {
  std::string out;
  write(out, indent, 0);
  return out;
}

void Json::write(std::string& out, const int indent, const int depth) const {
  const auto newline = [&](const int level) {
    if (indent > 0) {
      out += '\n';
      out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(level), ' ');
    }
  };
  if (std::holds_alternative<std::nullptr_t>(value_)) {
    out += "null";
  } else if (const auto* b = std::get_if<bool>(&value_)) {
    out += *b ? "true" : "false";
  } else if (const auto* x = std::get_if<double>(&value_)) {
    out += std::isfinite(*x) ? format_double(*x) : "null";
  } else if (const auto* n = std::get_if<std::int64_t>(&value_)) {
    out += std::to_string(*n);
  } else if (const auto* s = std::get_if<std::string>(&value_)) {
    out += json_quote(*s);
  } else if (const auto* a = std::get_if<Array>(&value_)) {
    if (a->empty()) {
      out += "[]";
      return;
    }
    out += '[';
    for (std::size_t i = 0; i < a->size(); ++i) {
      out += i == 0 ? "" : ",";
      newline(depth + 1);
      (*a)[i].write(out, indent, depth + 1);
    }
    newline(depth);
    out += ']';
  } else {
    const auto& o = std::get<Object>(value_);
    if (o.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    for (std::size_t i = 0; i < o.size(); ++i) {
      out += i == 0 ? "" : ",";
      newline(depth + 1);
      out += json_quote(o[i].first);
      out += indent > 0 ? ": " : ":";
      o[i].second.write(out, indent, depth + 1);
    }
    newline(depth);
    out += '}';
  }
}

}  // namespace flexb::out
