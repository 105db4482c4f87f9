#pragma once
/// \file Narrowing the late-area enclosure in worker processes, once a
/// failure is certain (parallel/worker_process.h).

#include "proofs/internal/cell_refinement.h"

namespace clm {

/// Narrows the enclosure of cells known to fail in `workers` processes,
/// after refining here until each would get enough undecided cells; here
/// after all if a worker died. `evaluations` have been spent already.
Refinement narrow_in_parallel(const CellEvaluator& evaluator, const Path& path, std::vector<Cell>& cells, std::size_t workers,
                              double tol_area, std::size_t budget, std::size_t evaluations, const ExpiryOf& expiry_of);

}  // namespace clm
