#pragma once
/// \file version.hpp
/// What built the library: the project's version and the git revision of its sources, recorded in
/// every run's outputs (docs/usage.md, "Outputs").

namespace isph {

/// The project's version, "MAJOR.MINOR.PATCH".
const char* version();
/// The git revision the library was built from (`git describe --always --dirty`: a commit's
/// abbreviated hash, "-dirty" with uncommitted changes), "unknown" outside a git checkout.
const char* revision();

} // namespace isph
