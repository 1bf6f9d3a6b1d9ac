#pragma once
// The catalog as Markdown (`gaitforge catalog`): every model with its costs, genes and
// options, the simulation settings and every optimizer's settings, each with its kind,
// default, range or choices, unit and meaning. Generated from the settings tables, so it is
// never out of date; doc/study-files.md explains the format around it.
#include <string>

#include "gaitforge/study/catalog.h"

namespace gaitforge::study {

std::string catalogMarkdown(const Catalog& catalog);

}  // namespace gaitforge::study
