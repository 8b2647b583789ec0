#pragma once
// payload: the mass and inertia of a (virtual) massive payload, control::PayloadModel.
//   payload: {file: ../payloads/payload-4500kg.yaml}
//   payload: {mass_kg: 300, inertia_kgm2: [4.48, 4.56, 4.57]}   # 3: diagonal, 9: row-major
// The file is read first, inline keys override it (hil/config/layered.h). Both keys are
// required, here or in the file. Validated where read: a positive mass, a symmetric positive
// definite inertia, each error at the key that gave the value.
#include "control/payload/payload_dynamics.h"
#include "hil/config/reader.h"

namespace moth::hil::config {

control::PayloadModel read_payload(Map& map, const Document& doc);

}  // namespace moth::hil::config
