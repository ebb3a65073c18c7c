#include "dutycycle/kinematics/hub_kinematics.hpp"

namespace dutycycle {

HubRates hub_rates(const HubKinematics& st, double u_dot, double u_ddot) {
  return {st.dgamma_R_du * u_dot, st.dgamma_L_du * u_dot,
          st.d2gamma_R_du2 * u_dot * u_dot + st.dgamma_R_du * u_ddot,
          st.d2gamma_L_du2 * u_dot * u_dot + st.dgamma_L_du * u_ddot};
}

}  // namespace dutycycle
