// ChaseCamera: the view that follows the plane, with inertia lag.
// Chase view: the ideal spot is planePos - planeFront * distance + planeUp * height,
// and each update closes the fraction 1 - exp(-sharpness * dt) of the gap to it (position)
// and to the plane's front and up (direction), so the lag is the same at any frame rate.
// Cockpit view: rigidly at the pilot's eye, looking along the plane's front.
// In both, the camera stays groundClearance metres above terrain and water.
// Plane vectors passed in are unit length, front perpendicular to up (FlightState's are).
#pragma once

#include <glm/glm.hpp>  // dvec3

#include "core/flight/flight_model.h"  // GroundQuery, surfaceHeight

namespace sky {

enum class ViewMode { Chase, Cockpit };

struct ChaseCameraParams {
  double distance = 18.0;  // m behind the plane
  double height = 5.0;     // m above the plane, along its up
  // Smaller is softer: more lag, more sense of speed (a steady speed v trails the ideal
  // spot by v / positionSharpness metres: 15 m at 120 m/s).
  double positionSharpness = 8.0;  // 1/s
  double rotationSharpness = 6.0;  // 1/s
  double groundClearance = 2.0;    // m above max(terrain, sea level)
  double cockpitEyeHeight = 1.0;   // m above the plane's centre, along its up
};

class ChaseCamera {
 public:
  explicit ChaseCamera(ChaseCameraParams params = {});

  // Eases towards the plane; dt in seconds (non-positive or non-finite: no easing).
  void update(const glm::dvec3& planePos, const glm::dvec3& planeFront, const glm::dvec3& planeUp,
              double dt, const GroundQuery& ground);

  // Jumps straight to the ideal spot and direction: use at spawn and respawn.
  void snapTo(const glm::dvec3& planePos, const glm::dvec3& planeFront, const glm::dvec3& planeUp,
              const GroundQuery& ground);

  // The spot the camera eases towards in the current view mode (before the ground clamp).
  glm::dvec3 idealPosition(const glm::dvec3& planePos, const glm::dvec3& planeFront,
                           const glm::dvec3& planeUp) const;

  void setViewMode(ViewMode mode) { mode_ = mode; }
  ViewMode viewMode() const { return mode_; }

  const glm::dvec3& position() const { return position_; }
  const glm::dvec3& front() const { return front_; }  // unit
  const glm::dvec3& up() const { return up_; }        // unit, perpendicular to front()

 private:
  void setDirection(const glm::dvec3& front, const glm::dvec3& up);
  void keepAboveSurface(const GroundQuery& ground);

  ChaseCameraParams params_;
  ViewMode mode_ = ViewMode::Chase;
  glm::dvec3 position_{0.0};
  glm::dvec3 front_{1.0, 0.0, 0.0};
  glm::dvec3 up_{0.0, 1.0, 0.0};
};

}  // namespace sky
