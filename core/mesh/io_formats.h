#pragma once
// Internal to core/mesh (not installed, not for other folders): the per-format readers and
// writers behind io.h, and the small parsing helpers they share. Readers take the whole file as
// one byte range (binary-safe) and the name to use in error messages; they throw
// Error(kInvalidInput) with "<name>, line N: ..." (text) or "<name>, byte offset N: ..." (binary).
// Writers assume a mesh already checked by check_mesh_for_writing (io.cpp).
// Thread-safety: all functions are re-entrant; no global state.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iosfwd>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "core/mesh/indexed_mesh.h"
#include "core/mesh/limits.h"

namespace dcquad::io_detail {

IndexedMesh read_obj(std::string_view data, const std::string& name, const MeshLimits& limits);
IndexedMesh read_off(std::string_view data, const std::string& name, const MeshLimits& limits);
IndexedMesh read_ply(std::string_view data, const std::string& name, const MeshLimits& limits);
IndexedMesh read_stl(std::string_view data, const std::string& name, const MeshLimits& limits);

void write_obj(std::ostream& out, const IndexedMesh& mesh);
void write_off(std::ostream& out, const IndexedMesh& mesh);
void write_ply(std::ostream& out, const IndexedMesh& mesh);
void write_msh(std::ostream& out, const IndexedMesh& mesh);  // polygons >4 sides fan-triangulated

// ---- errors (defined in io.cpp) -------------------------------------------------------------
[[noreturn]] void fail(const std::string& name, const std::string& what);
[[noreturn]] void fail_at_line(const std::string& name, std::size_t line, const std::string& what);
[[noreturn]] void fail_at_byte(const std::string& name, std::size_t offset,
                               const std::string& what);
// Throws Error(kInvalidInput) if a reader found no face at all (garbage, or a point cloud).
void require_faces(const IndexedMesh& mesh, const std::string& name);
// A short printable rendering of a token for error messages (control bytes escaped, clipped).
std::string quote(std::string_view token);

// ---- text scanning --------------------------------------------------------------------------
inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Splits text into lines at '\n'; a trailing '\r' is dropped ("\r\n" files).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  // The next line, without its terminator; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* begin = text_.data() + pos_;
    const void* nl = std::memchr(begin, '\n', text_.size() - pos_);
    std::size_t len =
        nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : text_.size() - pos_;
    pos_ += len + (nl ? 1 : 0);
    if (len > 0 && begin[len - 1] == '\r') --len;
    line = std::string_view(begin, len);
    ++line_;
    return true;
  }
  std::size_t line_number() const { return line_; }  // 1-based number of the last line returned
  std::size_t offset() const { return pos_; }        // byte offset of the next line
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

inline void skip_space(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  s.remove_prefix(i);
}

// Removes and returns the next whitespace-separated token of s (empty if none).
inline std::string_view next_token(std::string_view& s) {
  skip_space(s);
  std::size_t i = 0;
  while (i < s.size() && !is_space(s[i])) ++i;
  std::string_view token = s.substr(0, i);
  s.remove_prefix(i);
  return token;
}

// Parses a whole token as a double (accepts a leading '+', "nan", "inf"); false if not a number.
inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    // Over- or underflow: from_chars leaves value untouched; fall back to the saturated value.
    if (ptr != end) return false;
    std::string copy(token);
    value = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return ec == std::errc() && ptr == end;
}

// Parses a leading decimal integer of s (optional sign) and removes it from s; false if none.
inline bool parse_leading_int(std::string_view& s, long long& value) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin) return false;
  s.remove_prefix(static_cast<std::size_t>(ptr - s.data()));
  return true;
}

// Parses a whole token as a decimal integer; false if it is not one (or out of range).
inline bool parse_int(std::string_view token, long long& value) {
  return parse_leading_int(token, value) && token.empty();
}

// Whitespace-separated tokens over a whole text, counting lines for error messages.
class TokenCursor {
 public:
  explicit TokenCursor(std::string_view text, std::size_t first_line = 1)
      : text_(text), line_(first_line) {}
  // Skips whitespace; true if no token is left.
  bool at_end() {
    skip();
    return pos_ >= text_.size();
  }
  // The next token (empty at the end of the text).
  std::string_view next() {
    skip();
    std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // Skips the rest of the current line, including its terminator.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return line_; }  // line of the last token returned
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  void skip() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

// ---- binary scanning ------------------------------------------------------------------------
// Loads a T stored at p in little- (big_endian = false) or big-endian byte order.
template <class T>
T load(const char* p, bool big_endian) {
  static_assert(sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4 || sizeof(T) == 8);
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  constexpr bool host_big = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
  if (big_endian != host_big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
      unsigned char t = bytes[i];
      bytes[i] = bytes[sizeof(T) - 1 - i];
      bytes[sizeof(T) - 1 - i] = t;
    }
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

// ---- buffered output ------------------------------------------------------------------------
// Collects formatted output and hands it to the stream in large writes.
class OutBuffer {
 public:
  explicit OutBuffer(std::ostream& out);
  ~OutBuffer();  // does not flush: call flush() (it reports errors; a destructor cannot)
  OutBuffer(const OutBuffer&) = delete;
  OutBuffer& operator=(const OutBuffer&) = delete;

  void put(char c) {
    buf_.push_back(c);
    maybe_flush();
  }
  void put(std::string_view s) {
    buf_.append(s.data(), s.size());
    maybe_flush();
  }
  void put_double(double v);  // shortest representation that reads back to the same double
  void put_point(const Vec3& p) {  // "x y z" with put_double
    put_double(p.x());
    put(' ');
    put_double(p.y());
    put(' ');
    put_double(p.z());
  }
  void put_uint(std::uint64_t v) {
    char tmp[24];
    auto r = std::to_chars(tmp, tmp + sizeof(tmp), v);
    put(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  template <class T>
  void put_le(T v) {  // raw little-endian bytes of an arithmetic value
    char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    if constexpr (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    buf_.append(bytes, sizeof(T));
    maybe_flush();
  }
  // Writes out what is buffered. \throw Error(kIo) if the stream reports a failure.
  void flush();

 private:
  void maybe_flush() {
    if (buf_.size() >= kChunk) flush();
  }
  static constexpr std::size_t kChunk = 1 << 20;
  std::ostream& out_;
  std::string buf_;
};

// The sections every Gmsh MSH 4.1 file written here starts with: $MeshFormat, $Entities (one
// entity of dimension entity_dim, tag 1, with the points' bounding box) and $Nodes (one block on
// that entity, tags 1..#points). The caller writes $Elements.
void put_msh_preamble(OutBuffer& buf, const std::vector<Vec3>& points, int entity_dim);

}  // namespace dcquad::io_detail
