// SPDX-License-Identifier: MIT
/// \file
/// \brief Reaching LIGGGHTS 3.8.0's private fix style map (`Modify::fix_map`) without
///        rebuilding LIGGGHTS, to register a fix style from outside the library.
///
/// LIGGGHTS fills `Modify::fix_map` (style name -> creator function) in Modify's constructor
/// from the styles compiled into libliggghts; it has no public call to add one. The map is a
/// `private` member. Options considered:
///  - `#define private public` around `#include "modify.h"`: redefining a keyword is undefined
///    behaviour as soon as a standard header is included, and it silently changes every class
///    seen afterwards.
///  - `friend class Info` (Modify's only friend): libliggghts already defines
///    `LAMMPS_NS::Info`; a second definition would break the one-definition rule.
///  - Byte offsets into Modify: depends on the exact compiler and build of the library.
///  - Chosen: the C++ rule that access checking does not apply to the names used in an
///    explicit template instantiation ([temp.explicit]/12 in C++17, "The usual access checking
///    rules do not apply to names used to specify explicit instantiations"). Instantiating a
///    template with the pointer-to-member `&Modify::fix_map` as argument is therefore legal, and
///    the instantiation hands the pointer out through a friend function. It is standard C++,
///    type-checked against the header (a changed member type fails to compile), and touches
///    nothing else of Modify.
#pragma once

#include <liggghts/lammps.h>
#include <liggghts/modify.h>

#include <map>
#include <string>

namespace capillary_liggghts {

/// Type of the creator functions stored in the map (Modify's private typedef FixCreator).
using fix_creator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
/// Type of the member: `std::map<std::string, FixCreator>* Modify::fix_map`.
using fix_map_member = std::map<std::string, fix_creator>* LAMMPS_NS::Modify::*;

namespace detail {
struct fix_map_tag {
  friend fix_map_member member_of(fix_map_tag);
};
template <fix_map_member M>
struct fix_map_thief {
  friend fix_map_member member_of(fix_map_tag) { return M; }
};
// Explicit instantiation: the one place that names the private member (see above).
template struct fix_map_thief<&LAMMPS_NS::Modify::fix_map>;
}  // namespace detail

/// Adds (or replaces) fix style `name` in the engine's style map; `input` commands read
/// afterwards (e.g. `fix ID GROUP name ...`) create it like a built-in style.
inline void register_fix_style(LAMMPS_NS::LAMMPS& lmp, const std::string& name, fix_creator create) {
  std::map<std::string, fix_creator>* map = lmp.modify->*member_of(detail::fix_map_tag{});
  (*map)[name] = create;
}

/// The creator function LIGGGHTS expects for fix class T.
template <class T>
LAMMPS_NS::Fix* create_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

}  // namespace capillary_liggghts
