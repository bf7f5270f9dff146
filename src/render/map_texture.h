// The map's picture on the GPU (core/terrain/world_map.h), for the HUD's map window to show:
// an RGBA8 texture uploaded again whenever the map finishes a picture.
#pragma once

#include "core/terrain/world_map.h"
#include "render/gl.h"

namespace sky {

class MapTexture {
 public:
  MapTexture() = default;
  ~MapTexture() { release(); }
  MapTexture(const MapTexture&) = delete;
  MapTexture& operator=(const MapTexture&) = delete;

  // The texture of the map's latest picture (made, or uploaded again, when it is newer than the
  // one held); 0 while the map has none.
  GLuint of(const WorldMap& map);
  void release();  // deletes it (a no-op on a lost context); the next of() makes it again

 private:
  GLuint texture_ = 0;
  int revision_ = 0;  // the map's picture the texture holds (0: none)
};

}  // namespace sky
