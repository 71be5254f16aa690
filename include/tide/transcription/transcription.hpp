/// @file transcription.hpp
/// @brief The structure of any of tide's transcriptions on a mesh.
///
/// Layer: transcription.
#pragma once

#include "tide/transcription/hermite_simpson.hpp"
#include "tide/transcription/radau.hpp"
#include "tide/transcription/trapezoidal.hpp"

namespace tide::transcription {

/// Declared structure of `method` on `mesh` (points, weights, defects).
inline Structure make_structure(Method method, const Mesh& mesh) {
  switch (method) {
    case Method::Trapezoidal: return trapezoidal_structure(mesh);
    case Method::HermiteSimpson: return hermite_simpson_structure(mesh);
    case Method::Radau: return radau_structure(mesh);
  }
  ::tide::detail::throw_error<OptionError>("unknown transcription method");
}

}  // namespace tide::transcription
