#include "runtime/checkpoint.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "common/file_error.h"

namespace icebond::scenes {

namespace {
const char kMagic[] = "ICEBOND-CKPT\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header, const std::string& payload) {
  StateWriter head;
  head.write(header.formatVersion);
  head.writeString(header.icebondVersion);
  head.writeString(header.scene);
  head.write(header.threads);
  head.write(std::uint64_t(payload.size()));
  // the hash covers the header fields too (an edited thread count must not resume silently)
  head.write(fnv1a(payload.data(), payload.size(), fnv1a(head.bytes().data(), head.bytes().size())));
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError("cannot write checkpoint '" + tmp.string() + "'");
    out.write(kMagic, std::streamsize(kMagicSize));
    out.write(head.bytes().data(), std::streamsize(head.bytes().size()));
    out.write(payload.data(), std::streamsize(payload.size()));
    out.flush();
    if (!out) throw FileError("writing checkpoint '" + tmp.string() + "' failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw FileError("cannot rename '" + tmp.string() + "' to '" + file.string() + "': " + ec.message());
}

namespace {

// The file's first maxBytes bytes (all of it by default), after checking that it is a checkpoint.
std::string readStart(const std::filesystem::path& file, std::size_t maxBytes, const std::string& where) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw CheckpointError("no checkpoint at '" + file.string() + "' (was the run started with --checkpoint-every, "
                          "or interrupted?)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError("cannot read checkpoint '" + file.string() + "'");
  std::string bytes;
  if (maxBytes == std::string::npos) {
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } else {
    bytes.resize(maxBytes);
    in.read(bytes.data(), std::streamsize(maxBytes));
    bytes.resize(std::size_t(in.gcount()));
  }
  if (bytes.size() < kMagicSize || bytes.compare(0, kMagicSize, kMagic) != 0)
    throw CheckpointError(where + "not an IceBond checkpoint (bad magic)");
  return bytes;
}

// Reads and checks the header fields after the magic; r is left at the payload length.
void readHeaderFields(StateReader& r, CheckpointHeader& header, const std::string& where) {
  header.formatVersion = r.read<std::uint32_t>();
  if (header.formatVersion != kCheckpointFormatVersion)
    throw CheckpointError(where + "format version " + std::to_string(header.formatVersion) + ", this IceBond (" +
                          ICEBOND_VERSION + ") reads version " + std::to_string(kCheckpointFormatVersion));
  header.icebondVersion = r.readString();
  if (header.icebondVersion != ICEBOND_VERSION)
    throw CheckpointError(where + "written by IceBond " + header.icebondVersion + ", this is IceBond " +
                          ICEBOND_VERSION + ": resume with the version that wrote it");
  header.scene = r.readString();
  header.threads = r.read<std::int32_t>();
}

// Runs f, prefixing the message of a CheckpointError that does not name the file yet.
template <class F>
auto namingTheFile(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    if (m.rfind(where, 0) == 0) throw;
    throw CheckpointError(where + m);
  }
}

}  // namespace

CheckpointHeader readCheckpointHeader(const std::filesystem::path& file) {
  const std::string where = "checkpoint '" + file.string() + "': ";
  // the header is the magic, two short strings and a few numbers: it fits in the first 64 KiB
  const std::string bytes = readStart(file, 1 << 16, where);
  return namingTheFile(where, [&] {
    StateReader r(bytes.data() + kMagicSize, bytes.size() - kMagicSize);
    CheckpointHeader header;
    readHeaderFields(r, header, where);
    return header;
  });
}

std::string readCheckpoint(const std::filesystem::path& file, CheckpointHeader& header) {
  const std::string where = "checkpoint '" + file.string() + "': ";
  std::string bytes = readStart(file, std::string::npos, where);
  const std::size_t offset = namingTheFile(where, [&] {
    StateReader r(bytes.data() + kMagicSize, bytes.size() - kMagicSize);
    readHeaderFields(r, header, where);
    const std::uint64_t size = r.read<std::uint64_t>();
    const std::size_t headerEnd = kMagicSize + r.position();  // the header fields end with the size
    const std::uint64_t hash = r.read<std::uint64_t>();
    if (size != r.remaining())
      throw CheckpointError(where + "truncated or padded: payload of " + std::to_string(size) + " bytes, " +
                            std::to_string(r.remaining()) + " present");
    const std::size_t at = kMagicSize + r.position();
    const std::uint64_t headerHash = fnv1a(bytes.data() + kMagicSize, headerEnd - kMagicSize);
    if (fnv1a(bytes.data() + at, std::size_t(size), headerHash) != hash)
      throw CheckpointError(where + "corrupt or edited (content hash of header and payload differs)");
    return at;
  });
  bytes.erase(0, offset);  // the payload, without a second copy of it
  return bytes;
}

}  // namespace icebond::scenes
