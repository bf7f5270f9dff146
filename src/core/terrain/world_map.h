// The map's picture: a square of the world seen from straight above, in the land's own colours
// (terrain_colour.h) shaded by its relief, the sea by its depth. It is drawn in steps (WorldMap::
// step, one a frame): a block of Terrain::kGridBlock x kGridBlock heights each, then a band of
// as many rows coloured each, so no frame pays for more than a few tiles' worth; the picture
// shown stays until the next one is whole. Airfields, the plane and its track are the map window's to draw over it (MapView).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "core/terrain/terrain.h"  // Terrain, TileScratch

namespace sky {

inline constexpr int kMapBlocks = 4;                                // blocks along a side
inline constexpr int kMapPixels = kMapBlocks * Terrain::kGridBlock;  // 260 pixels along a side

// Which square a picture shows: x right (+x east), y down the picture (+z south).
struct MapView {
  glm::dvec2 centre{0.0};  // world (x, z) metres at the picture's middle
  double span = 80000.0;   // metres across
  double pixelMetres() const { return span / kMapPixels; }
  // Picture coordinates in pixels, 0..kMapPixels along each side (pixel i covers [i, i + 1)).
  glm::dvec2 toPicture(const glm::dvec2& world) const { return (world - centre) / pixelMetres() + 0.5 * kMapPixels; }
  glm::dvec2 toWorld(const glm::dvec2& picture) const { return centre + (picture - 0.5 * kMapPixels) * pixelMetres(); }
  bool operator==(const MapView& o) const { return centre == o.centre && span == o.span; }
};

// One pixel's colour (sRGB, 0..255) from its height and gradient (per metre) and the moisture:
// the preset's land colour, lit from the north-west over a relief exaggerated threefold, or
// the sea's blue darkening with the depth.
struct MapPixel {
  std::uint8_t r, g, b;
};
MapPixel mapPixel(TerrainPreset preset, double height, double ddx, double ddz, double moisture);

class WorldMap {
 public:
  WorldMap();

  // Starts the picture of `view` (the one being drawn, if any, is dropped).
  void begin(const MapView& view);
  // Takes the next step of the picture being drawn; its last makes it the one shown.
  // Returns true when that happened. Does nothing while none is being drawn.
  bool step(const Terrain& terrain);
  bool drawing() const { return next_ >= 0; }
  const MapView& drawingView() const { return drawing_; }

  bool hasPicture() const { return hasPicture_; }
  void clear();  // no picture (a new world), none being drawn
  const MapView& shown() const { return shown_; }
  // The picture shown: kMapPixels rows of kMapPixels RGBA pixels, row 0 at the smallest z.
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  int revision() const { return revision_; }  // counts the pictures finished (a texture's cue to upload)

 private:
  void colourRows(const Terrain& terrain, int firstRow, int rows);  // from the sampled heights

  MapView drawing_, shown_;
  int next_ = -1;  // the block to sample next; -1: none being drawn
  std::vector<double> heights_;        // the picture's samples, row-major
  std::vector<double> block_;          // one block's, as sampleGrid gives them
  std::vector<std::uint8_t> rgba_, colouring_;  // the picture shown, the one being coloured
  TileScratch scratch_;
  int revision_ = 0;
  bool hasPicture_ = false;
};

}  // namespace sky
