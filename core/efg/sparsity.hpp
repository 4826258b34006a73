// Sparsity of the EFG matrices and their assembly by 2x2 nodal blocks.
//
// Nodes I and J couple when their support rectangles overlap (a necessary condition for a
// quadrature point to see both). The pattern is built once per node set by range search;
// assembly then adds blocks in place (no triplet lists, no allocation per point). The
// emitted matrix holds the blocks of the node pairs that share at least one point (a subset
// of the pattern: supports that only touch, |x_I - x_J| = d_mI + d_mJ, share none).
//
// Domain integrals are assembled in parallel over a FIXED number of contiguous chunks of
// quadrature points (assemble_in_chunks): each chunk sums its points in order into its own
// accumulator and the chunks are then added in chunk order, so the matrix is bit-for-bit
// the same whatever the number of threads (OMP_NUM_THREADS).
#pragma once

#include "efg/mls_shape.hpp"
#include "efg/nodes.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace demefg::efg {

using SparseMatrix = Eigen::SparseMatrix<double>; ///< column-major, what the solvers take

/// Node-level compressed rows: row I lists the nodes J whose supports overlap I's, ascending.
/// The pattern is symmetric (J is in row I iff I is in row J).
class BlockPattern {
  public:
    explicit BlockPattern(const NodeSet& nodes);
    int nodes() const { return int(row_start_.size()) - 1; }
    int entries() const { return int(columns_.size()); }
    int row_start(int node) const { return row_start_[node]; }
    int row_end(int node) const { return row_start_[node + 1]; }
    int column(int entry) const { return columns_[entry]; }

  private:
    std::vector<int> row_start_, columns_;
};

/// Accumulates 2x2 blocks on a BlockPattern and emits the 2N x 2N sparse matrix with
/// degrees of freedom (u_x, u_y) of node I at rows 2I, 2I + 1. Storage is allocated in pages
/// of consecutive pattern entries when a point first reaches them, so an assembler for a
/// band of points or for a few boundary points does not hold (or zero) the whole pattern.
class BlockAssembler {
  public:
    explicit BlockAssembler(const BlockPattern& pattern);

    /// For one point with shape values `s`, adds block(a, b) (a 2x2 matrix for the pair of
    /// covering nodes s.nodes[a], s.nodes[b]) for every pair. Throws std::logic_error if a
    /// pair is missing from the pattern (the pattern was built for another node set).
    template <class BlockOf> void add_point(const ShapeValues& s, BlockOf block);

    SparseMatrix matrix() const;

  private:
    friend SparseMatrix assemble_in_chunks(
        const BlockPattern& pattern, std::size_t point_count,
        const std::function<void(std::size_t first, std::size_t last, BlockAssembler& chunk)>&
            add_points);
    // Pattern entry (I, J) stores the block of matrix rows (J) and columns (I): the pattern
    // is symmetric, so row I of the pattern lists column I of the matrix and matrix() writes
    // the column-major matrix directly, with no transposing copy.
    static constexpr int page_shift = 10; // 1024 entries (32 KiB of values) per page
    static constexpr int page_size = 1 << page_shift;
    struct Page {
        double values[4 * page_size] = {};     // per entry: (x,x), (x,y), (y,x), (y,y)
        unsigned char touched[page_size] = {}; // 1 where a point has added a block
    };
    // The matrix of the blocks summed over `parts` (same pattern) in their order.
    static SparseMatrix sum_matrix(const BlockPattern& pattern,
                                   const std::vector<const BlockAssembler*>& parts);
    void locate_row(const ShapeValues& s, int a);
    const BlockPattern* pattern_;
    std::vector<std::unique_ptr<Page>> pages_; // page p: entries [p, p + 1) * page_size
    std::vector<double*> slot_;        // values of entry (s.nodes[a], s.nodes[b]) for each b
    std::vector<unsigned char*> mark_; // its touched flag
};

template <class BlockOf> void BlockAssembler::add_point(const ShapeValues& s, BlockOf block) {
    const int n = s.size();
    for (int a = 0; a < n; ++a) {
        locate_row(s, a);
        for (int b = 0; b < n; ++b) {
            const Eigen::Matrix2d k = block(b, a); // matrix block (row node b, column node a)
            double* v = slot_[b];
            v[0] += k(0, 0);
            v[1] += k(0, 1);
            v[2] += k(1, 0);
            v[3] += k(1, 1);
            *mark_[b] = 1;
        }
    }
}

/// Number of chunks the `point_count` points are split into: a function of the point count
/// only (1 for small sets, where threads cost more than they save; at most 8), never of the
/// number of threads, so that the summation order and the result are fixed.
int assembly_chunks(std::size_t point_count);

/// Assembles a matrix from `point_count` points: calls add_points(first, last, chunk) for
/// each of the assembly_chunks(point_count) contiguous ranges [first, last), in parallel
/// (OpenMP), each with its own BlockAssembler, and adds the chunks in chunk order. An
/// exception thrown for a chunk is rethrown (that of the lowest chunk, i.e. of the first
/// failing point in point order) after all chunks have finished.
SparseMatrix assemble_in_chunks(const BlockPattern& pattern, std::size_t point_count,
                                const std::function<void(std::size_t first, std::size_t last,
                                                         BlockAssembler& chunk)>& add_points);

} // namespace demefg::efg
