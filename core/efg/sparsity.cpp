#include "efg/sparsity.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

namespace demefg::efg {

BlockPattern::BlockPattern(const NodeSet& nodes) {
    row_start_.assign(std::size_t(nodes.size()) + 1, 0);
    std::vector<int> row;
    for (int I = 0; I < nodes.size(); ++I) {
        nodes.nodes_overlapping(I, row);
        columns_.insert(columns_.end(), row.begin(), row.end());
        row_start_[I + 1] = int(columns_.size());
    }
}

BlockAssembler::BlockAssembler(const BlockPattern& pattern)
    : pattern_(&pattern), pages_(std::size_t((pattern.entries() + page_size - 1) >> page_shift)) {}

void BlockAssembler::locate_row(const ShapeValues& s, int a) {
    // Merge the sorted covering nodes with the sorted row of s.nodes[a].
    const int n = s.size();
    slot_.resize(n);
    mark_.resize(n);
    int e = pattern_->row_start(s.nodes[a]);
    const int end = pattern_->row_end(s.nodes[a]);
    for (int b = 0; b < n; ++b) {
        while (e < end && pattern_->column(e) < s.nodes[b])
            ++e;
        if (e == end || pattern_->column(e) != s.nodes[b])
            throw std::logic_error("efg assembly: nodes " + std::to_string(s.nodes[a]) + " and " +
                                   std::to_string(s.nodes[b]) +
                                   " share a point but not a pattern entry");
        std::unique_ptr<Page>& page = pages_[std::size_t(e >> page_shift)];
        if (!page) page = std::make_unique<Page>(); // zeroed
        const int i = e & (page_size - 1);
        slot_[b] = &page->values[4 * i];
        mark_[b] = &page->touched[i];
    }
}

SparseMatrix BlockAssembler::matrix() const {
    return sum_matrix(*pattern_, {this});
}

SparseMatrix BlockAssembler::sum_matrix(const BlockPattern& p,
                                        const std::vector<const BlockAssembler*>& parts) {
    const int dofs = 2 * p.nodes();
    // Entry e summed over the parts that store it, in the order of `parts`.
    const auto summed = [&](int e, double* v) {
        bool touched = false;
        v[0] = v[1] = v[2] = v[3] = 0.0;
        const std::size_t page = std::size_t(e >> page_shift);
        const int i = e & (page_size - 1);
        for (const BlockAssembler* part : parts) {
            const Page* q = part->pages_[page].get();
            if (!q) continue;
            touched = touched || q->touched[i];
            for (int k = 0; k < 4; ++k)
                v[k] += q->values[4 * i + k];
        }
        return touched;
    };
    const auto stored = [&](std::size_t page) {
        for (const BlockAssembler* part : parts)
            if (part->pages_[page]) return true;
        return false;
    };
    // Pass 1: the touched blocks (for the storage size); pass 2: fill, column by column.
    int blocks = 0;
    double v[4];
    for (std::size_t page = 0; page < parts.front()->pages_.size(); ++page) {
        if (!stored(page)) continue;
        const int e1 = std::min(p.entries(), int(page + 1) << page_shift);
        for (int e = int(page) << page_shift; e < e1; ++e)
            blocks += summed(e, v) ? 1 : 0;
    }
    SparseMatrix m(dofs, dofs);
    m.resizeNonZeros(4 * blocks);
    int* outer = m.outerIndexPtr();
    int* inner = m.innerIndexPtr();
    double* value = m.valuePtr();
    std::vector<int> rows;       // node J of each touched block of pattern row I
    std::vector<double> row_sum; // its 4 summed values
    int k = 0;
    for (int I = 0; I < p.nodes(); ++I) {
        rows.clear();
        row_sum.clear();
        for (int e = p.row_start(I); e < p.row_end(I); ++e)
            if (summed(e, v)) {
                rows.push_back(p.column(e));
                row_sum.insert(row_sum.end(), v, v + 4);
            }
        // Pattern row I holds matrix columns 2I (dof 0) and 2I + 1 (dof 1).
        for (int dof = 0; dof < 2; ++dof) {
            outer[2 * I + dof] = k;
            for (std::size_t b = 0; b < rows.size(); ++b) {
                inner[k] = 2 * rows[b];
                value[k++] = row_sum[4 * b + dof];
                inner[k] = 2 * rows[b] + 1;
                value[k++] = row_sum[4 * b + 2 + dof];
            }
        }
    }
    outer[dofs] = k;
    return m;
}

int assembly_chunks(std::size_t point_count) {
    // About 2,000 points per chunk below 8 chunks: a 20 x 4-node beam with 4 x 4 Gauss
    // points (912 points) is one chunk and never starts a thread.
    constexpr std::size_t points_per_chunk = 2000, max_chunks = 8;
    return int(std::clamp<std::size_t>(point_count / points_per_chunk, 1, max_chunks));
}

SparseMatrix assemble_in_chunks(const BlockPattern& pattern, std::size_t point_count,
                                const std::function<void(std::size_t first, std::size_t last,
                                                         BlockAssembler& chunk)>& add_points) {
    const int chunks = assembly_chunks(point_count);
    const std::size_t n = std::size_t(chunks);
    std::vector<BlockAssembler> parts;
    for (std::size_t c = 0; c < n; ++c)
        parts.emplace_back(pattern);
    std::vector<std::exception_ptr> failure(n);
    // An exception must not leave an OpenMP region: each chunk keeps its own.
#pragma omp parallel for schedule(dynamic, 1) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        const std::size_t first = point_count * std::size_t(c) / std::size_t(chunks);
        const std::size_t last = point_count * std::size_t(c + 1) / std::size_t(chunks);
        try {
            add_points(first, last, parts[std::size_t(c)]);
        } catch (...) {
            failure[std::size_t(c)] = std::current_exception();
        }
    }
    for (const std::exception_ptr& f : failure)
        if (f) std::rethrow_exception(f);
    std::vector<const BlockAssembler*> in_order;
    for (const BlockAssembler& part : parts)
        in_order.push_back(&part);
    return BlockAssembler::sum_matrix(pattern, in_order); // chunk order: a fixed summation
}

} // namespace demefg::efg
