/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Registry of the element families: the assembly and the conformance tests loop over it. */
#include <string.h>

#include "fe/beam/beam.h"
#include "fe/element.h"
#include "fe/shell/shell_mixed.h"

const csub_element_kind *const csub_element_kinds[] = {&csub_element_shell_mixed,
                                                       &csub_element_beam_mixed, NULL};

const csub_element_kind *csub_element_kind_find(const char *name)
{
  if (!name) return NULL;
  for (int i = 0; csub_element_kinds[i]; i++)
    if (strcmp(csub_element_kinds[i]->name, name) == 0) return csub_element_kinds[i];
  return NULL;
}
