/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub check`: build every substructure and print the model's size. */
#include "corosub/study.h"

int csub_study_validate_model(csub_context *ctx, const csub_model *model,
                              csub_study_support support)
{
  if (model->n_substructures == 0) {
    csub_model_location loc = {model->path, 1, 1};
    return csub_model_report(ctx, CSUB_EINPUT, &loc, "substructures",
                             "the model has no substructures (expected a `substructures:` block "
                             "with at least one mesh)");
  }
  for (int i = 0; i < model->n_substructures; i++) {
    csub_study_fe *s = NULL;
    int rc = csub_study_fe_build(ctx, model, i, NULL, support, &s);
    if (rc == CSUB_OK) rc = csub_study_fe_check_loads(ctx, s);
    csub_study_fe_free(&s);
    if (rc) return rc;
  }
  /* a nodal load acts on a system node some substructure's interface attaches */
  for (int c = 0; c < model->n_load_cases; c++) {
    const csub_model_load_case *lc = &model->load_cases[c];
    for (int k = 0; k < lc->n_items; k++) {
      const csub_model_load_item *it = &lc->items[k];
      if (it->kind != CSUB_LOAD_NODAL) continue;
      int attached = 0;
      for (int i = 0; i < model->n_substructures && !attached; i++)
        for (int j = 0; j < model->substructures[i].n_interfaces; j++)
          attached |= model->substructures[i].interfaces[j].node_index == it->node_index;
      if (!attached)
        return csub_model_report(ctx, CSUB_EINPUT, &it->loc, "loads.node",
                                 "load case '%s': node '%s' is not attached to a substructure "
                                 "(expected a node named by an interface)",
                                 lc->name, it->node);
    }
  }
  return CSUB_OK;
}

int csub_study_check(csub_context *ctx, const csub_model *model, FILE *out)
{
  /* Validate everything first: an invalid model prints nothing but the error. */
  int vrc = csub_study_validate_model(ctx, model, CSUB_SUPPORT_JOINTS_FIXED);
  if (vrc) return vrc;
  fprintf(out, "check: model = %s\n", model->name);
  fprintf(out, "check: hash = %s\n", model->hash);
  fprintf(out, "check: substructures = %d\n", model->n_substructures);
  fprintf(out, "check: system_nodes = %d\n", model->n_nodes);
  fprintf(out, "check: joints = %d\n", model->n_joints);
  csub_index total = 0;
  for (int i = 0; i < model->n_substructures; i++) {
    const csub_model_substructure *sub = &model->substructures[i];
    csub_study_fe *s = NULL;
    int rc = csub_study_fe_build(ctx, model, i, NULL, CSUB_SUPPORT_JOINTS_FIXED, &s);
    if (rc) return rc;
    csub_fe_counts c;
    csub_fe_counts_get(s->fe, &c);
    const char *name = sub->name;
    fprintf(out, "check: %s.mesh = %s\n", name, csub_mesh_kind_name(sub->mesh.kind));
    fprintf(out, "check: %s.element = %s\n", name,
            sub->element == CSUB_ELEMENT_BEAM_MIXED ? "beam_mixed" : "shell_mixed");
    fprintf(out, "check: %s.elements = %lld\n", name, (long long)csub_mesh_n_elements(s->mesh));
    fprintf(out, "check: %s.nodes = %lld\n", name, (long long)csub_mesh_n_nodes(s->mesh));
    fprintf(out, "check: %s.interfaces = %d\n", name, sub->n_interfaces);
    fprintf(out, "check: %s.unknowns = %lld\n", name, (long long)c.total);
    fprintf(out, "check: %s.unknowns_displacement = %lld\n", name, (long long)c.displacement);
    fprintf(out, "check: %s.unknowns_rotation = %lld\n", name, (long long)c.rotation);
    fprintf(out, "check: %s.unknowns_stress = %lld\n", name, (long long)c.stress);
    fprintf(out, "check: %s.dofs_eliminated = %lld\n", name, (long long)c.eliminated);
    fprintf(out, "check: %s.dofs_slave = %lld\n", name, (long long)c.slave);
    fprintf(out, "check: %s.reduction = %s\n", name, csub_reduction_kind_name(sub->reduction.kind));
    total += c.total;
    csub_study_fe_free(&s);
  }
  fprintf(out, "check: unknowns_total = %lld\n", (long long)total);
  return CSUB_OK;
}
