#pragma once
// The scene reference in Markdown, generated from the declarations (solvo info --markdown),
// so that docs/scene-reference.md cannot drift from the code.
#include <ostream>

#include "solvo/registry.hpp"

namespace solvo::app {

void print_plugin_text(std::ostream& out, const PluginInfo& plugin);
void print_reference_markdown(std::ostream& out);

/// The study-file reference of `solvo sweep` (docs/study-reference.md) as Markdown.
void print_study_reference_markdown(std::ostream& out);

}  // namespace solvo::app
