/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private: escaping of text written into XML attributes (VTU and PVD files). */
#ifndef CSUB_MESH_XML_H
#define CSUB_MESH_XML_H
#include <stdio.h>

/** Write s with & < > " ' replaced by their XML entities. */
static inline void csub_xml_escape(FILE *out, const char *s)
{
  for (; *s; s++) switch (*s) {
    case '&':
      fputs("&amp;", out);
      break;
    case '<':
      fputs("&lt;", out);
      break;
    case '>':
      fputs("&gt;", out);
      break;
    case '"':
      fputs("&quot;", out);
      break;
    case '\'':
      fputs("&apos;", out);
      break;
    default:
      fputc(*s, out);
    }
}
#endif
