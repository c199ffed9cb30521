// libFuzzer target for the service's chunked-upload decoder (server/upload.h) and the payload
// decoding behind it (server/convert.h decode_mesh, then repair_mesh, as Submit does).
// Input layout (so that valid uploads are reachable without forging SHA-256 digests):
//   byte 0  flags: bit 0 raw mode (the rest is a sequence of [uint16 little-endian length]
//           [serialized dcquad.v1.UploadRequest], the first of which should hold the JobSpec);
//           otherwise structured mode: bit 1 drop the end marker, bit 2 corrupt the SHA-256,
//           bit 3 byte_size off by one, bit 4 a gap in the chunk offsets, bit 5 a second spec,
//           bit 6 PACKED (counts from bytes 3..5)
//   byte 1  wire format (structured mode), byte 2 number of chunks - 1 (1..16)
//   bytes 3..5 (PACKED) vertex count, face count, face degree; the rest is the payload.
// Property: the decoder never crashes or throws anything but dcquad::Error; every refusal is a
// grpc::Status that is not OK and carries a message.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <openssl/evp.h>

#include "core/error.h"
#include "core/mesh/repair.h"
#include "server/convert.h"
#include "server/upload.h"

namespace {

namespace v1 = dcquad::v1;

void check(bool ok) {
  if (!ok) std::abort();
}

std::string sha256(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  return std::string(reinterpret_cast<const char*>(md), len);
}

// Submit's sequence: spec check, chunks, finish, decode, repair.
void run_upload(const std::vector<v1::UploadRequest>& messages) {
  if (messages.empty() || !messages[0].has_spec()) return;  // Submit refuses this up front
  const v1::JobSpec& spec = messages[0].spec();
  grpc::Status s = dcquad::server::check_upload_spec(spec, std::size_t{1} << 20);
  if (!s.ok()) {
    check(!s.error_message().empty());
    return;
  }
  dcquad::server::UploadAssembler upload(spec.mesh());
  for (std::size_t i = 1; i < messages.size() && !upload.ended(); ++i) {
    s = upload.add(messages[i]);
    if (!s.ok()) {
      check(!s.error_message().empty());
      return;
    }
  }
  s = upload.finish();
  if (!s.ok()) {
    check(!s.error_message().empty());
    return;
  }
  try {
    dcquad::IndexedMesh mesh = dcquad::server::decode_mesh(spec.mesh(), upload.payload(), "fuzz");
    (void)dcquad::repair_mesh(mesh, dcquad::RepairOptions{});
  } catch (const dcquad::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const std::uint8_t flags = data[0];
  std::vector<v1::UploadRequest> messages;
  if (flags & 1) {
    std::size_t pos = 1;
    while (pos + 2 <= size && messages.size() < 64) {
      const std::size_t len = data[pos] | (std::size_t{data[pos + 1]} << 8);
      pos += 2;
      const std::size_t n = std::min(len, size - pos);
      v1::UploadRequest m;
      if (!m.ParseFromArray(data + pos, static_cast<int>(n))) return 0;
      messages.push_back(std::move(m));
      pos += n;
    }
    run_upload(messages);
    return 0;
  }
  std::size_t pos = 3;
  v1::JobSpec spec;
  v1::MeshHeader* header = spec.mutable_mesh();
  header->set_format(static_cast<v1::MeshFormat>(data[1] % 8));
  if (flags & 64) {
    if (size < 6) return 0;
    header->set_format(v1::MESH_FORMAT_PACKED);
    header->set_vertex_count(data[3]);
    header->set_face_count(data[4]);
    header->set_face_degree(data[5] % 8);
    pos = 6;
  }
  const std::string payload(reinterpret_cast<const char*>(data + pos), size - pos);
  header->set_byte_size(payload.size() + ((flags & 8) ? 1 : 0));
  std::string digest = sha256(payload);
  if (flags & 4) digest[0] = static_cast<char>(digest[0] ^ 1);
  header->set_sha256(digest);
  v1::UploadRequest first;
  *first.mutable_spec() = spec;
  messages.push_back(first);
  const std::size_t chunks = (data[2] % 16) + 1;
  const std::size_t step = payload.size() / chunks + 1;
  for (std::size_t offset = 0; offset < payload.size(); offset += step) {
    v1::UploadRequest m;
    m.mutable_chunk()->set_offset(offset + ((flags & 16) && offset > 0 ? 1 : 0));
    m.mutable_chunk()->set_data(payload.substr(offset, step));
    messages.push_back(std::move(m));
    if ((flags & 32) && messages.size() == 2) messages.push_back(first);
  }
  if (!(flags & 2)) {
    v1::UploadRequest end;
    end.mutable_end();
    messages.push_back(std::move(end));
  }
  run_upload(messages);
  return 0;
}
