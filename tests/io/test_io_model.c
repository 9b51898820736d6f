/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Valid models: tube values, --set overrides, includes, expressions, hash, motion laws. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "corosub/model.h"
#include "testlib.h"

static const double PI = 3.14159265358979323846;

static csub_model *load(csub_context *ctx, const char *path, int n, const char *const *sets)
{
  csub_model *m = NULL;
  int st = csub_model_load(ctx, path, n, sets, &m);
  if (st != CSUB_OK) fprintf(stderr, "%s: %s\n", path, csub_context_last_error(ctx));
  CHECK_OK(st);
  return m;
}

static int ends_with(const char *s, const char *tail)
{
  size_t a = strlen(s), b = strlen(tail);
  return a >= b && strcmp(s + a - b, tail) == 0;
}

/* 1-based number of the first line of `file` that starts with `prefix`, 0 if none */
static int line_of(const char *file, const char *prefix)
{
  FILE *f = fopen(file, "r");
  char buf[512];
  int line = 0, found = 0;
  if (!f) return 0;
  while (!found && fgets(buf, sizeof buf, f)) {
    line++;
    found = strncmp(buf, prefix, strlen(prefix)) == 0;
  }
  fclose(f);
  return found ? line : 0;
}

static void test_tube(csub_context *ctx)
{
  csub_model *m = load(ctx, "models/tube.yaml", 0, NULL);
  if (m == NULL) return;
  CHECK(strcmp(m->name, "tube") == 0);
  CHECK(m->n_substructures == 1 && m->n_materials == 1 && m->n_nodes == 2);
  const csub_model_substructure *s = &m->substructures[0];
  CHECK(s->mesh.kind == CSUB_MESH_TUBE);
  CHECK_CLOSE(s->mesh.radius, 0.05, 0, 0);
  CHECK_CLOSE(s->mesh.length, 2.0, 0, 0);
  CHECK(s->mesh.n_circ == 20 && s->mesh.n_axial == 40 && s->mesh.half == 1);
  CHECK_CLOSE(s->mesh.grading, 1.0, 0, 0);
  CHECK_CLOSE(s->thickness, 0.5e-3, 1e-15, 0);
  CHECK(s->element == CSUB_ELEMENT_SHELL_MIXED);
  CHECK(s->mass_lumped == 0); /* consistent mass by default */
  /* material from the included base file, located there */
  const csub_model_material *mat = &m->materials[s->material_index];
  CHECK(strcmp(mat->name, "aluminium") == 0);
  CHECK_CLOSE(mat->young, 70e9, 0, 0);
  CHECK_CLOSE(mat->poisson, 0.3, 0, 0);
  CHECK_CLOSE(mat->density, 2700, 0, 0);
  CHECK(ends_with(mat->loc.file, "models/base/aluminium.yaml") && mat->loc.line == 5);
  /* the half model's symmetry plane z = 0: u_z, theta_x, theta_y fixed */
  CHECK(s->n_bcs == 1 && s->bcs[0].implied && s->bcs[0].kind == CSUB_BC_SYMMETRY);
  CHECK(s->bcs[0].normal_axis == 2);
  CHECK(s->bcs[0].dofs == (CSUB_DOF_UZ | CSUB_DOF_RX | CSUB_DOF_RY));
  CHECK(strcmp(s->bcs[0].set, "symmetry") == 0);
  /* rigid end cross-sections on the hub and tip nodes */
  CHECK(s->n_interfaces == 2);
  CHECK(strcmp(s->interfaces[0].set, "root") == 0 &&
        strcmp(m->nodes[s->interfaces[0].node_index].name, "hub") == 0);
  CHECK(strcmp(s->interfaces[1].set, "tip") == 0 &&
        strcmp(m->nodes[s->interfaces[1].node_index].name, "tip") == 0);
  CHECK_CLOSE(m->nodes[1].position[0], 2.0, 0, 0);
  CHECK(s->reduction.kind == CSUB_REDUCTION_FULL && s->reduction.load_case_index == 0);
  CHECK_CLOSE(s->reduction.d_factor, 1.5, 0, 0);
  /* hub law, tip mass, path load */
  CHECK(m->n_motions == 1 && m->motions[0].law == CSUB_MOTION_HUB_EQ25);
  CHECK_CLOSE(m->motions[0].scale, 1.0, 0, 0);
  CHECK_CLOSE(m->motions[0].axis[2], 1.0, 0, 0);
  CHECK(m->n_joints == 1 && m->joints[0].kind == CSUB_JOINT_PRESCRIBED_ROTATION);
  CHECK(m->joints[0].motion_index == 0 && m->joints[0].node_index == 0 &&
        m->joints[0].other_index == -1);
  CHECK(m->n_point_masses == 1 && strcmp(m->nodes[m->point_masses[0].node_index].name, "tip") == 0);
  CHECK_CLOSE(m->point_masses[0].mass, 55.0, 0, 0);
  CHECK(m->n_load_cases == 1 && strcmp(m->load_cases[0].name, "path") == 0);
  CHECK_CLOSE(m->load_cases[0].sign, -1.0, 0, 0);
  CHECK(m->load_cases[0].n_items == 1 && m->load_cases[0].items[0].kind == CSUB_LOAD_NODAL);
  CHECK_CLOSE(m->load_cases[0].items[0].force[1], 1.0, 0, 0);
  CHECK(m->solver.path.load_case_index == 0);
  CHECK_CLOSE(m->solver.path.max_deflection, 0.3, 0, 0);
  CHECK_CLOSE(m->solver.t_end, 3.0, 0, 0);
  CHECK_CLOSE(m->solver.rtol, 1e-6, 0, 0);
  CHECK(m->solver.max_steps == 100000 && m->solver.eigen.n_modes == 20);
  CHECK(m->solver.threads == 2);
  CHECK(m->solver.atol_velocity == 0); /* not given: atol for the velocities too */
  CHECK(strcmp(m->outputs.directory, "results/tube-20x40") == 0);
  CHECK(strcmp(m->outputs.basis_cache, "results/tube-reduce") == 0);
  CHECK(m->outputs.ovalization == CSUB_OVALIZATION_AUTO);
  CHECK(m->outputs.n_quantities == 3);
  const csub_model_output *q = &m->outputs.quantities[0];
  CHECK(q->kind == CSUB_OUTPUT_RELATIVE_DISPLACEMENT && q->component == 1);
  CHECK(strcmp(m->nodes[q->node_index].name, "tip") == 0 &&
        strcmp(m->nodes[q->frame_index].name, "hub") == 0);
  CHECK(m->outputs.quantities[1].joint_index == 0);
  CHECK(!m->has_gravity && m->damping_alpha == 0 && m->damping_beta == 0);
  /* parameter access */
  const csub_model_param *p;
  CHECK_OK(csub_model_parameter(m, "symmetry", &p));
  CHECK(p && p->is_string && strcmp(p->string, "half") == 0);
  CHECK_OK(csub_model_parameter(m, "tip_mass", &p));
  CHECK(p && !p->is_string);
  if (p) CHECK_CLOSE(p->number, 55, 0, 0);
  CHECK(csub_model_parameter(m, "nope", &p) == CSUB_ENOTFOUND && p == NULL);
  /* locations for later stages */
  char where[256];
  csub_model_location_format(&s->loc, where, sizeof where);
  /* the expected lines are found in the file itself (the model's comments change) */
  int tube_line = line_of("models/tube.yaml", "  tube:");
  char want[256];
  snprintf(want, sizeof want, "models/tube.yaml:%d:3", tube_line);
  CHECK(tube_line > 0 && strcmp(where, want) == 0);
  CHECK(csub_model_report(ctx, CSUB_EINPUT, &s->mesh_loc, "substructures.tube.mesh",
                          "no node set '%s'", "x") == CSUB_EINPUT);
  snprintf(want, sizeof want, "models/tube.yaml:%d:5: substructures.tube.mesh: no node set 'x'",
           tube_line + 1);
  CHECK(strcmp(csub_context_last_error(ctx), want) == 0);
  char h1[65], h2[65];
  csub_model_hash(m, h1);
  CHECK(strlen(h1) == 64 && strspn(h1, "0123456789abcdef") == 64);
  csub_model_free(&m);
  CHECK(m == NULL);
  csub_model_free(&m); /* NULL is fine */
  csub_model_free(NULL);
  m = load(ctx, "models/tube.yaml", 0, NULL);
  if (m) csub_model_hash(m, h2);
  CHECK(strcmp(h1, h2) == 0);
  csub_model_free(&m);
}

static void test_overrides(csub_context *ctx)
{
  const char *sets[] = {"symmetry=full", "n_circ=48", "accel_scale=1.5", "tip_mass=${2*20}",
                        "reduction=model2"};
  csub_model *m = load(ctx, "models/tube.yaml", 5, sets);
  csub_model *base = load(ctx, "models/tube.yaml", 0, NULL);
  if (m == NULL || base == NULL) goto done;
  const csub_model_substructure *s = &m->substructures[0];
  CHECK(s->mesh.half == 0 && s->n_bcs == 0); /* no symmetry plane on the full tube */
  CHECK(s->mesh.n_circ == 48 && s->mesh.n_axial == 40);
  CHECK_CLOSE(m->motions[0].scale, 1.5, 0, 0);
  CHECK_CLOSE(m->point_masses[0].mass, 40, 0, 0);
  CHECK(s->reduction.kind == CSUB_REDUCTION_MODEL2);
  CHECK(s->reduction.natural_modes == 10 && s->reduction.static_modes == 4);
  CHECK(s->reduction.load_case_index == 0);
  CHECK(strcmp(m->outputs.directory, "results/tube-48x40") == 0);
  const csub_model_param *p;
  CHECK_OK(csub_model_parameter(m, "symmetry", &p));
  CHECK(p && strcmp(p->string, "full") == 0 && strcmp(p->loc.file, "--set") == 0 &&
        p->loc.line == 1 && p->loc.col == 10);
  CHECK(strcmp(m->hash, base->hash) != 0);
done:
  csub_model_free(&m);
  csub_model_free(&base);
  /* the variant file: includes tube.yaml and overrides two parameters; --set beats both */
  const char *more[] = {"n_axial=80"};
  m = load(ctx, "models/tube-full.yaml", 1, more);
  if (m) {
    CHECK(strcmp(m->name, "tube-full") == 0);
    CHECK(m->substructures[0].mesh.half == 0 && m->substructures[0].mesh.n_circ == 40);
    CHECK(m->substructures[0].mesh.n_axial == 80);
    CHECK(strcmp(m->outputs.directory, "results/tube-40x80") == 0);
  }
  csub_model_free(&m);
}

static double param(const csub_model *m, const char *name)
{
  const csub_model_param *p = NULL;
  if (csub_model_parameter(m, name, &p) != CSUB_OK || p->is_string) return NAN;
  return p->number;
}

static void test_includes(csub_context *ctx)
{
  csub_model *m = load(ctx, "tests/io/data/inc_top.yaml", 0, NULL);
  if (m) {
    CHECK_CLOSE(param(m, "x"), 1, 0, 0); /* only in inc_a */
    CHECK_CLOSE(param(m, "y"), 2, 0, 0); /* sub/inc_b (later include) beats inc_a */
    CHECK_CLOSE(param(m, "z"), 3, 0, 0); /* the including file beats both */
    CHECK_CLOSE(param(m, "w"), 4, 0, 0); /* sub/inc_d, included relative to sub/ */
    CHECK_CLOSE(param(m, "derived"), 21, 0, 0);
    CHECK(m->n_materials == 1);
    CHECK_CLOSE(m->materials[0].young, 70e9, 0, 0); /* deep merge keeps the rest */
    CHECK_CLOSE(m->materials[0].density, 2800, 0, 0);
    const csub_model_param *p;
    CHECK_OK(csub_model_parameter(m, "w", &p));
    CHECK(p && strcmp(p->loc.file, "tests/io/data/sub/inc_d.yaml") == 0 && p->loc.line == 2);
  }
  csub_model_free(&m);
  const char *sets[] = {"x=10", "y=${x / 5}"};
  m = load(ctx, "tests/io/data/inc_top.yaml", 2, sets);
  if (m) {
    CHECK_CLOSE(param(m, "y"), 2, 0, 0);
    CHECK_CLOSE(param(m, "derived"), 30, 0, 0);
  }
  csub_model_free(&m);
}

static void test_expressions(csub_context *ctx)
{
  csub_model *m = load(ctx, "tests/io/data/expr.yaml", 0, NULL);
  if (m == NULL) return;
  CHECK_CLOSE(param(m, "circumference"), 2 * PI * 0.05, 1e-15, 0);
  CHECK_CLOSE(param(m, "area"), PI * 0.05 * 0.05, 1e-15, 0);
  const csub_model_param *p;
  CHECK_OK(csub_model_parameter(m, "label", &p));
  CHECK(p && p->is_string && strcmp(p->string, "r50mm") == 0);
  CHECK(strcmp(m->outputs.directory, "r50mm") == 0);
  const double *a = m->nodes[0].position, *b = m->nodes[1].position;
  CHECK_CLOSE(a[0], 0.3141592653589793, 1e-15, 0);
  CHECK_CLOSE(a[1], -0.05, 0, 0);
  CHECK_CLOSE(a[2], 0.05, 0, 0);
  CHECK_CLOSE(b[0], sqrt(2.0) * cos(PI / 4), 1e-15, 0);
  CHECK_CLOSE(b[1], 1.5, 0, 0);
  CHECK_CLOSE(b[2], 7, 1e-14, 0);
  csub_model_free(&m);
}

static void test_hash(csub_context *ctx)
{
  csub_model *a = load(ctx, "tests/io/data/hash_a.yaml", 0, NULL);
  csub_model *b = load(ctx, "tests/io/data/hash_b.yaml", 0, NULL);
  csub_model *c = load(ctx, "tests/io/data/hash_c.yaml", 0, NULL);
  const char *sets[] = {"e=7e10"};
  csub_model *d = load(ctx, "tests/io/data/hash_a.yaml", 1, sets);
  if (a && b && c && d) {
    CHECK(strcmp(a->hash, b->hash) == 0); /* formatting, order, comments do not count */
    CHECK(strcmp(a->hash, c->hash) != 0); /* a changed density does */
    CHECK(strcmp(a->hash, d->hash) == 0); /* an override to the same value does not */
  }
  csub_model_free(&a);
  csub_model_free(&b);
  csub_model_free(&c);
  csub_model_free(&d);
}

/* `mass: lumped` in a substructure. */
static void test_mass_kind(csub_context *ctx)
{
  csub_model *m = load(ctx, "tests/io/data/lumped.yaml", 0, NULL);
  if (m == NULL) return;
  CHECK(m->n_substructures == 1 && m->substructures[0].mass_lumped == 1);
  csub_model_free(&m);
}

static void test_spinup_beam(csub_context *ctx)
{
  csub_model *m = load(ctx, "models/spinup-beam.yaml", 0, NULL);
  if (m == NULL) return;
  const csub_model_substructure *s = &m->substructures[0];
  const csub_model_material *mat = &m->materials[s->material_index];
  const csub_model_beam_section *b = &s->section;
  CHECK(s->mesh.kind == CSUB_MESH_LINE && s->element == CSUB_ELEMENT_BEAM_MIXED);
  CHECK_CLOSE(s->mesh.length, 10, 0, 0);
  /* Simo & Vu-Quoc's products, recovered from material + section */
  double G = mat->young / (2 * (1 + mat->poisson));
  CHECK_CLOSE(mat->young * b->area, 2.8e7, 1e-14, 0);
  CHECK_CLOSE(G * b->shear_area_y, 1.0e7, 1e-14, 0);
  CHECK_CLOSE(mat->young * b->iy, 1.4e4, 1e-14, 0);
  CHECK_CLOSE(mat->density * b->area, 1.2, 1e-14, 0);
  CHECK_CLOSE(mat->density * b->iy, 6.0e-4, 1e-14, 0);
  const csub_model_motion *mo = &m->motions[0];
  CHECK(mo->law == CSUB_MOTION_SPINUP);
  CHECK_CLOSE(mo->omega_s, 4, 0, 0);
  CHECK_CLOSE(mo->t_s, 15, 0, 0);
  CHECK_CLOSE(m->solver.t_end, 30, 0, 0);
  csub_model_free(&m);
}

static void check_derivatives(const csub_model_motion *mo, double t)
{
  double p0, w0, a0, pp, pm, wp, wm, h = 1e-5;
  csub_model_motion_eval(mo, t, &p0, &w0, &a0);
  csub_model_motion_eval(mo, t + h, &pp, &wp, NULL);
  csub_model_motion_eval(mo, t - h, &pm, &wm, NULL);
  CHECK_CLOSE(w0, (pp - pm) / (2 * h), 1e-7, 1e-8);
  CHECK_CLOSE(a0, (wp - wm) / (2 * h), 1e-6, 1e-7);
}

static void test_motions(csub_context *ctx)
{
  csub_model_motion hub = {.law = CSUB_MOTION_HUB_EQ25, .scale = 1};
  double p, w, a;
  /* Eq. (25) by hand: a(0.25) = -5.71*0.25; the hub is back at rest at t = 2 */
  csub_model_motion_eval(&hub, 0.25, &p, &w, &a);
  CHECK_CLOSE(a, -1.4275, 1e-14, 0);
  csub_model_motion_eval(&hub, 0.5, &p, &w, &a);
  CHECK_CLOSE(p, -5.71 * 0.125 / 6, 1e-13, 0);
  CHECK_CLOSE(w, -5.71 * 0.125, 1e-13, 0);
  csub_model_motion_eval(&hub, 1.0, &p, &w, &a);
  CHECK_CLOSE(a, 0, 0, 1e-14);
  csub_model_motion_eval(&hub, 2.0, &p, &w, &a);
  CHECK_CLOSE(w, 0, 0, 1e-13);
  CHECK_CLOSE(p, -1.4275, 1e-13, 0); /* = -5.71/4: integral of the triangle-wave profile */
  csub_model_motion_eval(&hub, 3.0, &p, &w, &a);
  CHECK_CLOSE(p, -1.4275, 1e-13, 0);
  CHECK_CLOSE(w, 0, 0, 1e-13);
  CHECK(a == 0);
  hub.scale = 1.5;
  csub_model_motion_eval(&hub, 1.75, NULL, NULL, &a);
  CHECK_CLOSE(a, 1.5 * (11.42 - 5.71 * 1.75), 1e-13, 0);
  hub.scale = 1;
  for (double t = 0.1; t < 2.5; t += 0.3) check_derivatives(&hub, t);

  csub_model_motion spin = {.law = CSUB_MOTION_SPINUP, .omega_s = 4, .t_s = 15};
  csub_model_motion_eval(&spin, 15, &p, &w, &a);
  CHECK_CLOSE(p, 4 * 15 / 2.0, 1e-14, 0);
  CHECK_CLOSE(w, 4, 1e-14, 0);
  CHECK_CLOSE(a, 0, 0, 1e-14);
  csub_model_motion_eval(&spin, 7.5, &p, &w, &a);
  CHECK_CLOSE(p, 4.0 / 15 * (7.5 * 7.5 / 2 + pow(15 / (2 * PI), 2) * (-2)), 1e-14, 0);
  CHECK_CLOSE(a, 4.0 / 15 * 2, 1e-14, 0);
  csub_model_motion_eval(&spin, 30, &p, &w, &a);
  CHECK_CLOSE(p, 90, 1e-14, 0);
  for (double t = 0.7; t < 30; t += 2.1) check_derivatives(&spin, t);

  csub_model *m = load(ctx, "tests/io/data/table.yaml", 0, NULL);
  if (m) {
    CHECK(m->n_motions == 2 && m->motions[1].n_table == 3);
    csub_model_motion_eval(&m->motions[0], 3, &p, &w, &a); /* constant 2 rad/s^2: psi = t^2 */
    CHECK_CLOSE(p, 9, 1e-14, 0);
    CHECK_CLOSE(w, 6, 1e-14, 0);
    csub_model_motion_eval(&m->motions[1], 2, &p, &w, &a); /* CSV angle table */
    CHECK_CLOSE(p, 1.0, 1e-14, 0);
    CHECK_CLOSE(w, 0.5, 1e-14, 0);
    CHECK_CLOSE(m->motions[1].axis[0], 1, 0, 0);
  }
  csub_model_free(&m);
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  test_tube(ctx);
  test_overrides(ctx);
  test_includes(ctx);
  test_expressions(ctx);
  test_hash(ctx);
  test_spinup_beam(ctx);
  test_mass_kind(ctx);
  test_motions(ctx);
  csub_context_free(&ctx);
  return csub_test_summary("test_io_model");
}
