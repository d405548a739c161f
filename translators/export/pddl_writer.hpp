#pragma once
/// @file
/// Writes the lifted PDDL AST back as PDDL text that IPC planners read: lowercase names,
/// one action per block, requirements reduced to what the text actually uses.

#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"

namespace corvid::exporter {

/// The requirement flags (":strips", ":typing", ...) that `domain` and `problem` use, in a
/// fixed order; ":strips" alone when nothing beyond STRIPS is used.
std::vector<std::string> usedRequirements(const pddl::Domain& domain,
                                          const pddl::Problem* problem = nullptr);

/// Layout choices of the writer.
struct WriteStyle {
  /// `?x ?y - t` (true) or `?x - t ?y - t` (false; some planners' grammars want the latter).
  bool groupTypedLists = true;
};

/// The domain as PDDL text. `requirements` replaces the computed list when non-empty.
std::string writeDomain(const pddl::Domain& domain,
                        const std::vector<std::string>& requirements = {},
                        const WriteStyle& style = {});

/// The problem as PDDL text. `requirements` is written only when non-empty.
std::string writeProblem(const pddl::Problem& problem,
                         const std::vector<std::string>& requirements = {},
                         const WriteStyle& style = {});

/// Pieces, exposed for tests and for the compatibility writer.
std::string writeFormula(const pddl::Formula& f);
std::string writeEffect(const pddl::Effect& e);
std::string writeAtom(const pddl::Atom& a);

}  // namespace corvid::exporter
