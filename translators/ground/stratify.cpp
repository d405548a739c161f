#include "translators/ground/grounder.hpp"

namespace corvid::ground {

std::vector<int> stratify(const NormalTask& task) {
  const int n = static_cast<int>(task.predicates.size());
  std::vector<int> stratum(n, -1);
  int numDerived = 0;
  for (int p = 0; p < n; ++p)
    if (task.predicates[p].derived) {
      stratum[p] = 0;
      ++numDerived;
    }
  // Longest-path relaxation: a positive dependency keeps the stratum, a negative one raises it.
  // Without a negative cycle every stratum stays below the number of derived predicates.
  for (bool changed = true; changed;) {
    changed = false;
    for (const NAxiom& ax : task.axioms)
      for (const NLiteral& l : ax.body) {
        if (!task.predicates[l.predicate].derived) continue;
        int need = stratum[l.predicate] + (l.negated ? 1 : 0);
        if (stratum[ax.head] < need) {
          stratum[ax.head] = need;
          changed = true;
          if (need >= numDerived) {
            const NPredicate& p = task.predicates[ax.head];
            throw InputError(SourceLocation{p.file, p.loc.line, p.loc.column},
                             "derived predicates are not stratifiable: " + p.name +
                                 " depends on its own negation");
          }
        }
      }
  }
  return stratum;
}

}  // namespace corvid::ground
