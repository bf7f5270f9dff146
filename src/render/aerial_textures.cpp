#include "render/aerial_textures.h"

#include "render/texture_sampling.h"  // the tables' edges are the first and last texels' centres

namespace sky {

AerialTextures::~AerialTextures() { release(); }

void AerialTextures::release() {
  if (inscatter_) glDeleteTextures(1, &inscatter_);
  if (transmittance_) glDeleteTextures(1, &transmittance_);
  inscatter_ = transmittance_ = 0;
}

void AerialTextures::init() {
  release();
  glGenTextures(1, &inscatter_);
  glBindTexture(GL_TEXTURE_3D, inscatter_);
  sampleLinearClamped(GL_TEXTURE_3D);
  glGenTextures(1, &transmittance_);
  glBindTexture(GL_TEXTURE_2D, transmittance_);
  sampleLinearClamped(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindTexture(GL_TEXTURE_3D, 0);
  if (!inscatterTexels_.empty()) upload();
}

void AerialTextures::set(const AirTables& tables) {
  inscatterTexels_ = tables.aerialInscatter;
  transmittanceTexels_ = tables.aerialTransmittance;
  if (inscatter_) upload();
}

void AerialTextures::upload() {
  // GLES 3 takes float data into a half-float texture (converted by the driver).
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_3D, inscatter_);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA16F, AirTables::kAerialAzimuths, AirTables::kAerialElevations,
               AirTables::kAerialSlices, 0, GL_RGBA, GL_FLOAT, inscatterTexels_.data());
  glBindTexture(GL_TEXTURE_3D, 0);
  glBindTexture(GL_TEXTURE_2D, transmittance_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, AirTables::kAerialElevations, AirTables::kAerialSlices, 0, GL_RGBA,
               GL_FLOAT, transmittanceTexels_.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace sky
