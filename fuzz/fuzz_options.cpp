// libFuzzer target for options parsing (server/convert.h to_core_options, output_format,
// to_core_format, and the spec checks of server/upload.h). The input is a serialized
// dcquad.v1.JobSpec; byte 0 also picks the server's thread cap (1..8).
// Property: every value is either accepted into RemeshOptions that satisfy the documented ranges
// (threads in [1, cap], target_quads > 0, feature angle in [0, 180], smoothing <= 10000) or
// refused with dcquad::Error(kInvalidInput); check_upload_spec never throws.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "core/error.h"
#include "server/convert.h"
#include "server/upload.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const unsigned cap = (data[0] % 8) + 1;
  dcquad::v1::JobSpec spec;
  if (!spec.ParseFromArray(data + 1, static_cast<int>(size - 1))) return 0;
  (void)dcquad::server::check_upload_spec(spec, std::size_t{1} << 20);
  try {
    const dcquad::RemeshOptions o = dcquad::server::to_core_options(spec.options(), cap);
    check(o.threads && *o.threads >= 1 && *o.threads <= cap);
    if (o.target_quads) check(*o.target_quads > 0);
    check(o.feature_angle_deg >= 0 && o.feature_angle_deg <= 180);
    check(o.smooth.iterations >= 0 && o.smooth.iterations <= 10000);
    const dcquad::MeshFormat f = dcquad::server::output_format(spec.options().output_format());
    check(f != dcquad::MeshFormat::kStl);
    check(!dcquad::server::file_extension(dcquad::server::to_wire_format(f)).empty());
  } catch (const dcquad::Error& e) {
    check(e.kind() == dcquad::ErrorKind::kInvalidInput);
  }
  try {
    (void)dcquad::server::to_core_format(spec.mesh().format());
  } catch (const dcquad::Error& e) {
    check(e.kind() == dcquad::ErrorKind::kInvalidInput);
  }
  return 0;
}
