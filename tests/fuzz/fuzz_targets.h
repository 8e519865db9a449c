#pragma once
// Fuzz targets: every reader of outside input, fed raw
// bytes. A target returns normally when the reader accepts the input or
// refuses it with sb::Error (the clean refusal every reader promises); any
// other exception, a crash, a sanitizer report or a hang is a finding.
// The same targets run under libFuzzer (fuzz_entry.cpp, clang, ./run fuzz)
// and replay their corpora and crash regressions in the normal build
// (fuzz_replay.cpp, ctest fuzz.replay.NAME).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sb::fuzz {

// The targets' names: mesh_obj, mesh_off, mesh_ply, mesh_stl, mesh_vtp,
// sketch, session, project, image_png, image_gif, image_pgm, cla, mh_target,
// mh_skel, mh_weights, boxes, index.
const std::vector<std::string>& targetNames();

// Runs one input through the named target: true when the reader accepted it,
// false when it refused it with sb::Error. Throws std::invalid_argument for an unknown name.
bool runTarget(const std::string& name, const std::uint8_t* data, std::size_t size);

} // namespace sb::fuzz
