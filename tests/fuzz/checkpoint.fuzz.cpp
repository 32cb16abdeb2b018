// SPDX-License-Identifier: MIT
// libFuzzer harness: the hollow-cylinder checkpoint loader (capillary/dem/scenario/
// hollow_cylinder.hpp: read_checkpoint_header(), load(); the engine blob of
// capillary/dem/state_blob.hpp) on arbitrary bytes. It must refuse with checkpoint_error or
// accept, never crash, read out of bounds or trip UBSan; an accepted state must be safe to use
// (frame(), result() and a few steps of advance() are run on it).
//
// Every input is tried twice: as it is (nearly always refused by the XXH64 trailer, which is
// the point of that check), and resealed, its last 8 bytes replaced by the XXH64 of the rest,
// so that a mutation inside the file reaches the record parser behind the checksum, as a
// file written by a faulty build or made on purpose would.
#include <capillary/dem/io/checksum.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace sc = capillary::dem::scenario;

namespace {

void try_load(const std::string& bytes) {
  try {
    std::istringstream is(bytes);
    (void)sc::read_checkpoint_header(is);
  } catch (const sc::checkpoint_error&) {
  }
  sc::hollow_cylinder<> h;
  try {
    std::istringstream is(bytes);
    h.load(is);
  } catch (const sc::checkpoint_error&) {
    return;
  } catch (const capillary::invalid_argument&) {  // a card or engine parameter out of range
    return;
  }
  (void)h.frame();
  try {
    (void)h.result();
  } catch (const capillary::dem::analysis::heap_error&) {  // no heap to measure: a valid answer
  }
  for (int k = 0; k < 3 && !h.done() && h.current_phase() != sc::phase::generate; ++k) h.advance();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try_load(bytes);
  if (size >= 8) {
    std::string sealed = bytes.substr(0, size - 8);
    const std::uint64_t sum = capillary::dem::io::checksum64(sealed);
    sealed.append(reinterpret_cast<const char*>(&sum), sizeof sum);
    try_load(sealed);
  }
  return 0;
}
