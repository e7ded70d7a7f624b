/* lqi-gains 0.1.0 design airsat-lqi --format header --precision 9: lqi-continuous gains of the plant airsat (continuous time) */
/* u = -K_STATE (x - x_ref) - K_INTEGRAL z, dz/dt = y_ref - y */
/* states: x, y, theta, vx, vy, omega; inputs: Fx, Fy, tau; integrated: x, y, theta; integral_scale = 1 */
#ifndef AIRSAT_GAINS_H
#define AIRSAT_GAINS_H

#define AIRSAT_STATES 6
#define AIRSAT_INPUTS 3
#define AIRSAT_INTEGRATED 3
#define AIRSAT_DT_S 0.0f

static const float AIRSAT_K_STATE[AIRSAT_INPUTS][AIRSAT_STATES] = {
  { 164.90415f, 0.0f, 0.0f, 362.150476f, 0.0f, 0.0f },
  { 0.0f, 164.90415f, 0.0f, 0.0f, 362.150476f, 0.0f },
  { 0.0f, 0.0f, 0.112024822f, 0.0f, 0.0f, 7.75278487f }
};

static const float AIRSAT_K_INTEGRAL[AIRSAT_INPUTS][AIRSAT_INTEGRATED] = {
  { -35.7770876f, 0.0f, 0.0f },
  { 0.0f, -35.7770876f, 0.0f },
  { 0.0f, 0.0f, -3.46585632e-05f }
};

#endif /* AIRSAT_GAINS_H */
