// SPDX-License-Identifier: MIT
// sample_options: how build_sample() turns a periodic tessellation into a finite sample: with the complete cells
// and their jagged outline (the paper, docs/model.md §1.2 item 4), or cut to the lattice rectangle (straight sides).
#pragma once

namespace polygrain::geometry {

struct sample_options {
  /// false (default, the paper's sample): every polygon is a complete cell of the periodic tessellation, so the
  /// sample's outline is jagged and cells of border seeds stick out of the lattice rectangle.
  /// true: the polygons are the Voronoi cells of the seeds alone (their periodic images ignored) within the
  /// rectangle [0, nx·ℓ] × [0, ny·ℓ]: the sample is exactly that rectangle. Cells away from the border (no edge
  /// shared with a periodic image, all vertices inside the rectangle) are the same as in the jagged sample.
  bool clip_to_rectangle = false;
};

}  // namespace polygrain::geometry
