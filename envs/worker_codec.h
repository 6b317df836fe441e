#pragma once
/// The field encoding of the worker protocol (envs/worker_protocol.h). Every message and every
/// struct inside one lists its fields once, in wire order, in a `visit` (as EnvOptions::visit
/// does for the options):
///
///   template <class V>
///   void visit(V& v) {
///     v("seed", seed);
///     v("scenario", scenario);
///   }
///
/// and one walk over that list writes the message (FieldWriter), reads it back (FieldReader),
/// gives its smallest size (wire_min_bytes) and the schema text the handshake compares
/// (schema_text, fingerprint). Arguments after the field (an option's description and rule) are
/// ignored; `v.group(name, g)` is a nested struct.
///
/// Types and their bytes, in the machine's byte order (both processes run on one machine):
///   bool              u8 0/1 (other values are refused)
///   integers, double  their fixed-width bytes (doubles bit-exact)
///   enums             i32; the enum needs gin::config::Names<E> (other values are refused)
///   std::string       u32 length, then the bytes
///   std::vector<T>    u32 count, then the elements (a count that cannot fit is refused)
///   std::array<T, N>  the N elements
///   a struct          its fields: its member visit(), or visit_fields(v, value) below for the
///                     types of gin/scene.h
/// Readers check every length against the bytes left and throw ProtocolError naming the
/// message, the field's path ("result.info.step", "frame.agents[3].x") and what was expected.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gin/config_rules.h"
#include "gin/error.h"
#include "gin/scene.h"

namespace gin::envs::protocol {

/// A message that does not follow the format (truncated, garbage, wrong type, other schema).
class ProtocolError : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

// ---- the field lists of the scene types (gin/scene.h has no visit of its own) ---------------

template <class V>
void visit_fields(V& v, Vec2& p) {
  v("x", p.x);
  v("y", p.y);
}
template <class V>
void visit_fields(V& v, AgentState& a) {
  v("id", a.id);
  v("x", a.x);
  v("y", a.y);
  v("yaw", a.yaw);
  v("vx", a.vx);
  v("vy", a.vy);
  v("ax", a.ax);
  v("ay", a.ay);
  v("yaw_rate", a.yaw_rate);
  v("length", a.length);
  v("width", a.width);
}
template <class V>
void visit_fields(V& v, Frame& f) {
  v("time", f.time);
  v("ego", f.ego);
  v("agents", f.agents);
}
// A field added to these structs goes into the lists above as well.
static_assert(sizeof(Vec2) == 2 * sizeof(double), "gin::Vec2 changed: update visit_fields");
static_assert(sizeof(AgentState) == sizeof(std::int64_t) + 10 * sizeof(double),
              "gin::AgentState changed: update visit_fields");

namespace detail {

template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_array : std::false_type {};
template <class T, std::size_t N>
struct is_array<std::array<T, N>> : std::true_type {};
template <class T, class = void>
struct has_visit : std::false_type {};
template <class T>
struct has_visit<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<int&>()))>>
    : std::true_type {};

/// A field written as one value (no fields of its own).
template <class T>
inline constexpr bool is_leaf =
    std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, std::string>;

}  // namespace detail

/// Walks the fields of `value` with `v`: its member visit(), else visit_fields().
template <class V, class T>
void visit_struct(V& v, T& value) {
  if constexpr (detail::has_visit<T>::value)
    value.visit(v);
  else
    visit_fields(v, value);
}

/// The name of a leaf type in errors and in the schema: "bool", "f64", "i32", "u64", "str",
/// "enum".
template <class T>
constexpr const char* wire_tag() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    return "enum";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "str";
  } else if constexpr (std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == 8, "only double crosses the pipe");
    return "f64";
  } else {
    static_assert(std::is_integral_v<T>);
    constexpr bool s = std::is_signed_v<T>;
    if constexpr (sizeof(T) == 1) return s ? "i8" : "u8";
    if constexpr (sizeof(T) == 2) return s ? "i16" : "u16";
    if constexpr (sizeof(T) == 4) return s ? "i32" : "u32";
    if constexpr (sizeof(T) == 8) return s ? "i64" : "u64";
  }
}

/// The walk's dispatch: `v(name, field, ...)` and `v.group(name, g)` reach Derived::field.
template <class Derived>
class FieldWalker {
 public:
  template <class T, class... Rest>
  void operator()(const char* name, T& value, Rest&&...) {
    static_cast<Derived&>(*this).field(name, value);
  }
  template <class G>
  void group(const char* name, G& g) {
    static_cast<Derived&>(*this).field(name, g);
  }
};

// ---- writing ---------------------------------------------------------------------------------

/// Appends values to a message under construction.
class Writer {
 public:
  template <class T>
  void value(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = v ? 1 : 0;
      raw(&b, 1);
    } else if constexpr (std::is_enum_v<T>) {
      const std::int32_t e = static_cast<std::int32_t>(v);
      raw(&e, sizeof e);
    } else if constexpr (std::is_same_v<T, std::string>) {
      value(static_cast<std::uint32_t>(v.size()));
      bytes_.append(v);
    } else {
      static_assert(std::is_arithmetic_v<T>);
      raw(&v, sizeof v);
    }
  }
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class FieldWriter : public FieldWalker<FieldWriter> {
 public:
  explicit FieldWriter(Writer& w) : w_(w) {}

  template <class T>
  void field(const char*, T& value) {
    if constexpr (detail::is_leaf<T>) {
      w_.value(value);
    } else if constexpr (detail::is_vector<T>::value) {
      w_.value(static_cast<std::uint32_t>(value.size()));
      for (auto& element : value) field(nullptr, element);
    } else if constexpr (detail::is_array<T>::value) {
      for (auto& element : value) field(nullptr, element);
    } else {
      visit_struct(*this, value);
    }
  }

 private:
  Writer& w_;
};

// ---- reading ---------------------------------------------------------------------------------

/// Reads the values of one message's payload; every read names the field it expects.
class Reader {
 public:
  /// `message` names the message in errors ("StepDone"); `payload` must outlive the reader.
  Reader(std::string message, const std::string& payload);

  template <class T>
  void value(const char* field, T& out) {
    if constexpr (std::is_same_v<T, bool>) {
      out = boolean(field);
    } else if constexpr (std::is_enum_v<T>) {
      out = enumeration<T>(field);
    } else if constexpr (std::is_same_v<T, std::string>) {
      out = str(field);
    } else {
      static_assert(std::is_arithmetic_v<T>);
      raw(&out, sizeof out, field, wire_tag<T>());
    }
  }
  /// A list's element count, checked against the bytes left (each element takes at least
  /// `min_element_bytes`).
  std::uint32_t count(const char* field, std::size_t min_element_bytes);

  /// Fields read until leave() are named below `name` ("info.step"); a null name adds nothing.
  void enter(const char* name);
  /// The innermost entered list's element being read ("agents[3].x").
  void index(std::size_t i);
  void leave();
  /// The path of `field` (null: of the element being read) below the entered names.
  std::string where(const char* field) const;

  /// Throws when bytes are left over.
  void finish() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Segment {
    const char* name;
    std::int64_t index;  ///< -1: not a list
  };
  void raw(void* out, std::size_t n, const char* field, const char* tag);
  bool boolean(const char* field);
  std::string str(const char* field);
  template <class E>
  E enumeration(const char* field) {
    std::int32_t v = 0;
    raw(&v, sizeof v, field, "enum");
    std::string known;
    for (const auto& [e, name] : config::Names<E>::entries) {
      if (static_cast<std::int32_t>(e) == v) return e;
      known += (known.empty() ? "" : ", ") + std::string(name) + " (" +
               std::to_string(static_cast<std::int32_t>(e)) + ")";
    }
    fail(where(field) + ": expected one of " + known + ", got " + std::to_string(v));
  }

  std::string name_;
  const std::string& data_;
  std::size_t pos_ = 0;
  std::vector<Segment> path_;
};

/// The fewest bytes a T takes on the wire (a list or string: its count).
template <class T>
std::size_t wire_min_bytes();

class MinBytesCounter : public FieldWalker<MinBytesCounter> {
 public:
  template <class T>
  void field(const char*, T&) {
    total += wire_min_bytes<T>();
  }
  std::size_t total = 0;
};

template <class T>
std::size_t wire_min_bytes() {
  if constexpr (std::is_same_v<T, bool>) {
    return 1;
  } else if constexpr (std::is_enum_v<T>) {
    return sizeof(std::int32_t);
  } else if constexpr (std::is_arithmetic_v<T>) {
    return sizeof(T);
  } else if constexpr (std::is_same_v<T, std::string> || detail::is_vector<T>::value) {
    return sizeof(std::uint32_t);
  } else if constexpr (detail::is_array<T>::value) {
    return std::tuple_size_v<T> * wire_min_bytes<typename T::value_type>();
  } else {
    static const std::size_t bytes = [] {
      T probe{};
      MinBytesCounter c;
      visit_struct(c, probe);
      return c.total;
    }();
    return bytes;
  }
}

class FieldReader : public FieldWalker<FieldReader> {
 public:
  explicit FieldReader(Reader& r) : r_(r) {}

  template <class T>
  void field(const char* name, T& value) {
    if constexpr (detail::is_leaf<T>) {
      r_.value(name, value);
    } else if constexpr (detail::is_vector<T>::value) {
      const std::uint32_t n = r_.count(name, wire_min_bytes<typename T::value_type>());
      value.clear();
      value.resize(n);
      elements(name, value);
    } else if constexpr (detail::is_array<T>::value) {
      elements(name, value);
    } else {
      r_.enter(name);
      visit_struct(*this, value);
      r_.leave();
    }
  }

 private:
  template <class List>
  void elements(const char* name, List& list) {
    r_.enter(name);
    for (std::size_t i = 0; i < list.size(); ++i) {
      r_.index(i);
      field(nullptr, list[i]);
    }
    r_.leave();
  }
  Reader& r_;
};

// ---- the schema --------------------------------------------------------------------------------

/// The schema text of a walk: every field's name and type in order, nested structs in braces,
/// enums with their names and values ("seed:u64;scenario{route_edges:list[:str;];...}").
class SchemaWriter : public FieldWalker<SchemaWriter> {
 public:
  template <class T>
  void field(const char* name, T& value) {
    text += name ? name : "";
    if constexpr (detail::is_leaf<T>) {
      text += ':';
      text += wire_tag<T>();
      if constexpr (std::is_enum_v<T>)
        for (const auto& [e, n] : config::Names<T>::entries)
          text += " " + std::string(n) + "=" + std::to_string(static_cast<std::int32_t>(e));
      text += ';';
    } else if constexpr (detail::is_vector<T>::value || detail::is_array<T>::value) {
      if constexpr (detail::is_vector<T>::value)
        text += ":list[";
      else
        text += ":array" + std::to_string(std::tuple_size_v<T>) + "[";
      typename T::value_type element{};
      field(nullptr, element);
      text += "];";
    } else {
      text += '{';
      visit_struct(*this, value);
      text += '}';
    }
  }
  std::string text;
};

/// The schema text of a T (a default-constructed one is walked).
template <class T>
std::string schema_text() {
  T probe{};
  SchemaWriter s;
  visit_struct(s, probe);
  return s.text;
}

/// FNV-1a (64 bits) of `text`.
std::uint64_t fingerprint(const std::string& text);

/// The fingerprint of a T's schema: it changes with any field added, removed, renamed, moved or
/// retyped (also in nested structs and enums).
template <class T>
std::uint64_t fingerprint_of() {
  return fingerprint(schema_text<T>());
}

}  // namespace gin::envs::protocol
