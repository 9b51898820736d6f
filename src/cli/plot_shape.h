/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The buckled shape of a tube from a result folder's VTU series (`corosub plot`, seed
 * Fig. 11): the local radial deflection of every node relative to the best-fit rigid
 * motion of its cross-section, at the state of the largest such deflection. */
#ifndef CSUB_CLI_PLOT_SHAPE_H
#define CSUB_CLI_PLOT_SHAPE_H

typedef struct cli_shape {
  long n_rings, n_ring; /* cross-sections (equal reference x) and nodes per section */
  double *x;            /* [n_rings] axial reference position of each section [m] */
  double *theta;        /* [n_rings * n_ring] angle of each node about the axis [deg] */
  double *w;            /* [n_rings * n_ring] radial deflection, outward positive [m] */
  double time;          /* the chosen state's time [s] */
  double w_max;         /* its largest |w| [m] */
  double w_max_x;       /* and where: the section's x [m] */
  double w_max_theta;   /* and angle [deg] */
  long n_states;        /* states of the series searched (time >= from) */
  char file[256];       /* the chosen state's VTU, relative to the folder */
} cli_shape;

/**
 * Reads DIR/run.pvd and, of its states with time >= from (all when from is NaN), the one
 * whose largest |w| is largest. Nodes are grouped into cross-sections by their reference
 * x (consecutive nodes, as the tube generator numbers them); each section's rigid motion
 * (rotation by Gauss-Newton on SO(3), translation of its centroid) is the least-squares
 * fit of its deformed nodes, w the remaining displacement along the reference outward
 * normal of the section's circle (fitted to its reference nodes).
 * @return 0 found; 1 nothing to draw (no run.pvd, no state after `from`, not a tube along
 *         x): `why` says which; -1 unreadable or out of memory (message on stderr).
 */
int cli_shape_buckled(const char *dir, double from, cli_shape *s, char *why,
                      unsigned long why_size);

/** Frees the arrays (safe on a zeroed struct). */
void cli_shape_free(cli_shape *s);

#endif
