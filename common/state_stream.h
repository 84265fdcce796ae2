#pragma once
// Binary state streams for checkpoints (DESIGN.md section 7): every object whose state the future
// depends on writes it with saveState(StateWriter&) and reads it back with loadState(StateReader&),
// in the same order. Values are stored as their raw bytes (little-endian machines, IEEE doubles), so a
// loaded state is bitwise the saved one. A reader never reads past its buffer: a truncated or
// damaged stream throws CheckpointError, never crashes. Header-only, no dependencies beyond the
// standard library (Eigen's fixed-size types are plain arrays of doubles and go through write()).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace icebond {

// A checkpoint that cannot be read: truncated, corrupt, wrong version, or not from this scene.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class T>
  void write(const T& value) {
    static_assert(std::is_standard_layout_v<T>, "write() stores raw bytes: standard-layout types only");
    const char* p = reinterpret_cast<const char*>(&value);
    m_bytes.append(p, sizeof(T));
  }
  template <class T>
  void writeVector(const std::vector<T>& v) {
    static_assert(std::is_standard_layout_v<T>, "writeVector() stores raw bytes: standard-layout types only");
    write(std::uint64_t(v.size()));
    if (!v.empty()) m_bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void writeString(const std::string& s) {
    write(std::uint64_t(s.size()));
    m_bytes.append(s);
  }
  // A short tag before each section: a reader that finds another tag knows the layout differs.
  void tag(const char* name) { writeString(name); }
  const std::string& bytes() const { return m_bytes; }
  std::string& bytes() { return m_bytes; }

 private:
  std::string m_bytes;
};

class StateReader {
 public:
  StateReader(const char* data, std::size_t size) : m_data(data), m_size(size) {}
  explicit StateReader(const std::string& bytes) : StateReader(bytes.data(), bytes.size()) {}

  template <class T>
  T read() {
    static_assert(std::is_standard_layout_v<T>, "read() loads raw bytes: standard-layout types only");
    need(sizeof(T), "a value");
    T value;
    std::memcpy(reinterpret_cast<char*>(&value), m_data + m_pos, sizeof(T));
    m_pos += sizeof(T);
    return value;
  }
  template <class T>
  void read(T& value) {
    value = read<T>();
  }
  template <class T>
  void readVector(std::vector<T>& v) {
    const std::uint64_t n = read<std::uint64_t>();
    if (n > (m_size - m_pos) / (sizeof(T) ? sizeof(T) : 1))
      throw CheckpointError("checkpoint is truncated or corrupt: an array of " + std::to_string(n) +
                            " entries does not fit in the " + std::to_string(m_size - m_pos) + " bytes left");
    v.resize(std::size_t(n));
    if (n) std::memcpy(reinterpret_cast<char*>(v.data()), m_data + m_pos, std::size_t(n) * sizeof(T));
    m_pos += std::size_t(n) * sizeof(T);
  }
  std::string readString() {
    const std::uint64_t n = read<std::uint64_t>();
    need(n, "a string");
    std::string s(m_data + m_pos, std::size_t(n));
    m_pos += std::size_t(n);
    return s;
  }
  // Reads a tag and checks it is `name`.
  void expectTag(const char* name) {
    const std::uint64_t n = read<std::uint64_t>();
    if (n > 64 || n > m_size - m_pos)
      throw CheckpointError(std::string("checkpoint is corrupt: section '") + name + "' not found at byte " +
                            std::to_string(m_pos));
    const std::string s(m_data + m_pos, std::size_t(n));
    m_pos += std::size_t(n);
    if (s != name)
      throw CheckpointError(std::string("checkpoint layout differs: expected section '") + name + "', found '" + s +
                            "' (written by another version or another scene set-up)");
  }
  // Checks that a count stored in the stream equals the count the rebuilt scene has.
  void expectCount(const char* what, std::uint64_t expected) {
    const std::uint64_t n = read<std::uint64_t>();
    if (n != expected)
      throw CheckpointError(std::string("checkpoint does not match the scene: ") + what + " " + std::to_string(n) +
                            " in the checkpoint, " + std::to_string(expected) + " in the rebuilt scene");
  }
  std::size_t position() const { return m_pos; }
  std::size_t remaining() const { return m_size - m_pos; }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > m_size - m_pos)
      throw CheckpointError(std::string("checkpoint is truncated: ") + what + " of " + std::to_string(n) +
                            " bytes at byte " + std::to_string(m_pos) + " of " + std::to_string(m_size));
  }
  const char* m_data;
  std::size_t m_size;
  std::size_t m_pos = 0;
};

// FNV-1a over a byte string: the checkpoint's content hash (`h` continues a hash over earlier bytes).
inline std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace icebond
