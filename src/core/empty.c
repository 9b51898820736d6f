/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Placeholder translation unit so a room with no sources yet still builds. */
typedef int csub_empty_translation_unit;
