#pragma once

#include <s2sim/sim/oriented_box.h>
#include <s2sim/sim/pose2.h>
#include <s2sim/sim/vehicle_parameters.h>

// Conversions between SUMO's reporting conventions and the scene's (NAVSIM's) conventions.
//
// SUMO reports a vehicle's position as the centre of its front bumper and its angle in compass
// degrees (0 = north = +y, clockwise). Persons are reported the same way: the striping model
// keeps a pedestrian's position at its front in walking direction (the pedestrian occupies
// [pos - length, pos] along its path) and its angle is the walking direction.
// Scenes hold box centres for objects, the rear-axle centre for the ego, headings in radians
// counter-clockwise from +x, and ego velocities/accelerations in the ego frame.
namespace s2sim::scenarios::sumo_conversion {

// Pacifica footprint (nuPlan's ego): the SUMO vehicle type every candidate "human" ego uses.
inline constexpr double kPacificaLength_m = 5.176;
inline constexpr double kPacificaWidth_m = 2.297;
inline constexpr double kPacificaFrontLength_m = sim::pacifica_parameters().front_length;  // 4.049

// heading = pi/2 - angle_deg * pi/180, normalised to [-pi, pi].
double heading_from_compass_deg(double angle_deg);
// Inverse: compass degrees in [0, 360).
double compass_deg_from_heading(double heading_rad);

// Ego: rear axle = front bumper - front_length along the heading.
sim::Pose2 rear_axle_from_front_bumper(const sim::Point2& front_bumper, double heading_rad,
                                       double front_length_m = kPacificaFrontLength_m);
sim::Point2 front_bumper_from_rear_axle(const sim::Pose2& rear_axle,
                                        double front_length_m = kPacificaFrontLength_m);

// Objects: box centre = front bumper - length/2 along the heading.
sim::Pose2 box_centre_from_front_bumper(const sim::Point2& front_bumper, double heading_rad,
                                        double length_m);
sim::Point2 front_bumper_from_box_centre(const sim::Pose2& box_centre, double length_m);

// Global velocity of a body moving at `speed_mps` along `heading_rad`. SUMO's speed is the
// longitudinal one; the lateral speed of a sublane lane change (at most 1 m/s) is left out.
sim::Point2 global_velocity(double speed_mps, double heading_rad);

// Yaw rate from the headings one sample before and after (central difference over 2 * dt).
double yaw_rate(double heading_before_rad, double heading_after_rad, double dt_s);

// Ego-frame velocity and acceleration at the rear axle. The kinematic bicycle model has no
// lateral slip at the rear axle, so vy = 0; vx is SUMO's speed, ax its longitudinal
// acceleration, ay the centripetal acceleration speed * yaw_rate.
struct EgoFrameDynamics {
  double vx = 0.0;
  double vy = 0.0;
  double ax = 0.0;
  double ay = 0.0;
};
EgoFrameDynamics ego_frame_dynamics(double speed_mps, double acceleration_mps2,
                                    double yaw_rate_radps);

}  // namespace s2sim::scenarios::sumo_conversion
