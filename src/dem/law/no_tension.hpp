// ASFORD's no-tension rule: a contact whose total normal force would pull loses its whole force
// history (aggregate and binder, normal and shear) and starts afresh, unless binder tension is kept
// (PairConstants::binder_tension; no_tension = 0 then, 1 for ASBAL's rule: a double for vector lanes).
#pragma once

namespace asbal::dem::law {

inline bool tension_cut(double fn_total, double no_tension) { return (fn_total < 0 ? no_tension : 0.0) != 0; }

}  // namespace asbal::dem::law
