// Variable and constraint ordering of the transcribed NLP (thesis Appendix E).
//
// z = (u(:,1), ..., u(:,nu), x(:,1), ..., x(:,nx), t_d)                              (E.2)
// g = (D, Psi, C): defects ordered by state then shooting node (E.4), initial then final
// boundary conditions (E.6), path constraints ordered by constraint then grid point (E.5);
// the first n_eq() entries are equalities, the rest are inequalities g <= 0          (E.7)
//
// Single shooting is the case of two state nodes (tau = 0 and tau = 1), full discretisation
// the case where every control grid point is a state node (T_x = T_u).
#pragma once

#include <string>
#include <vector>

namespace gnc::sensitivity {

struct Layout {
  int nx = 0;               // states
  int nu = 0;               // controls
  int nc = 0;               // path constraints per grid point
  int n_initial = 0;        // initial boundary conditions psi_s
  int n_final = 0;          // final boundary conditions psi_f
  bool free_duration = false;
  std::vector<double> tau;  // control grid T_u (4.74), 0 = tau(1) < ... < tau(lu) = 1
  std::vector<int> nodes;   // indices into tau of the state grid T_x (4.81), first 0, last lu-1

  int lu() const { return static_cast<int>(tau.size()); }
  int lx() const { return static_cast<int>(nodes.size()); }
  int arcs() const { return lx() - 1; }
  int nz() const { return nu * lu() + nx * lx() + (free_duration ? 1 : 0); }
  int n_defects() const { return nx * arcs(); }
  int n_eq() const { return n_defects() + n_initial + n_final; }
  int ng() const { return n_eq() + nc * lu(); }
  int n_controls() const { return nu * lu(); }

  int u(int i, int j) const { return j * lu() + i; }                  // u(i,j), grid point i
  int x(int k, int j) const { return nu * lu() + j * lx() + k; }      // x(k,j), state node k
  int td() const { return nu * lu() + nx * lx(); }                    // only if free_duration
  int defect(int k, int j) const { return j * arcs() + k; }           // d(k,j), arc k
  int initial(int m) const { return n_defects() + m; }
  int final(int m) const { return n_defects() + n_initial + m; }
  int path(int i, int j) const { return n_eq() + j * lu() + i; }      // c(i,j)

  // Empty if the layout is consistent, else a message naming the offending field.
  std::string validate() const;
};

// lu equidistant points on [0, 1].
std::vector<double> equidistant_grid(int lu);

// State node indices for `arcs` shooting arcs on a grid of lu points, each arc holding as equal
// a share of the integration steps as possible: arcs = 1 is single shooting, arcs = lu - 1
// full discretisation.
std::vector<int> shooting_nodes(int lu, int arcs);

}  // namespace gnc::sensitivity
