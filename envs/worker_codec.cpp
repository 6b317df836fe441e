#include "envs/worker_codec.h"

namespace gin::envs::protocol {

std::uint64_t fingerprint(const std::string& text) {
  constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t h = kOffsetBasis;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= kPrime;
  }
  return h;
}

Reader::Reader(std::string message, const std::string& payload)
    : name_(std::move(message)), data_(payload) {
  path_.reserve(8);
}

void Reader::fail(const std::string& what) const {
  throw ProtocolError("malformed " + name_ + " message: " + what);
}

void Reader::enter(const char* name) { path_.push_back({name, -1}); }
void Reader::index(std::size_t i) { path_.back().index = static_cast<std::int64_t>(i); }
void Reader::leave() { path_.pop_back(); }

std::string Reader::where(const char* field) const {
  std::string s;
  auto add_name = [&s](const char* name) {
    if (name == nullptr) return;
    if (!s.empty()) s += '.';
    s += name;
  };
  for (const Segment& seg : path_) {
    add_name(seg.name);
    if (seg.index >= 0) s += "[" + std::to_string(seg.index) + "]";
  }
  add_name(field);
  return s;
}

void Reader::raw(void* out, std::size_t n, const char* field, const char* tag) {
  if (data_.size() - pos_ < n)
    fail("truncated at byte " + std::to_string(pos_) + ": expected " + where(field) + " (" + tag +
         ", " + std::to_string(n) + " bytes), " + std::to_string(data_.size() - pos_) + " left");
  std::memcpy(out, data_.data() + pos_, n);
  pos_ += n;
}

bool Reader::boolean(const char* field) {
  std::uint8_t v = 0;
  raw(&v, 1, field, "bool");
  if (v > 1) fail(where(field) + ": expected a bool (0 or 1), got " + std::to_string(v));
  return v == 1;
}

std::string Reader::str(const char* field) {
  std::uint32_t n = 0;
  raw(&n, sizeof n, field, "str");
  if (data_.size() - pos_ < n)
    fail("truncated at byte " + std::to_string(pos_) + ": expected " + where(field) +
         " (a string of " + std::to_string(n) + " bytes), " + std::to_string(data_.size() - pos_) +
         " left");
  std::string s = data_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::uint32_t Reader::count(const char* field, std::size_t min_element_bytes) {
  std::uint32_t n = 0;
  raw(&n, sizeof n, field, "list");
  if (static_cast<std::uint64_t>(n) * min_element_bytes > data_.size() - pos_)
    fail(where(field) + ": a list of " + std::to_string(n) + " elements does not fit in the " +
         std::to_string(data_.size() - pos_) + " bytes left");
  return n;
}

void Reader::finish() const {
  if (pos_ != data_.size())
    fail(std::to_string(data_.size() - pos_) + " unexpected bytes after the last field");
}

}  // namespace gin::envs::protocol
