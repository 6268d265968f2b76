//! The block lower-triangular form of a square matrix's zero pattern
//! (Dulmage and Mendelsohn's fine decomposition, by a perfect matching of
//! rows to columns and Tarjan's strongly connected components): the diagonal
//! blocks in an order in which each can be solved once the ones before it
//! are. A control cycle's Jacobian folded for one arm has structural zeros
//! (the wrist joints of a spherical wrist do not move its centre), and its
//! solve then costs two small eliminations instead of one large one.

/// The diagonal blocks of `pattern` (`true`: a nonzero entry) as (rows,
/// columns), in solving order: block `k`'s rows have nonzeros only in its own
/// columns and those of blocks before it. `None` if the pattern has no
/// perfect matching (structurally singular).
pub(crate) fn block_triangular(pattern: &[Vec<bool>]) -> Option<Vec<(Vec<usize>, Vec<usize>)>> {
    let n = pattern.len();
    if pattern.iter().any(|row| row.len() != n) {
        return None;
    }
    // row_of[c]: the row matched to column c (augmenting paths, Kuhn).
    let mut row_of: Vec<Option<usize>> = vec![None; n];
    fn augment(r: usize, pattern: &[Vec<bool>], seen: &mut [bool], row_of: &mut [Option<usize>]) -> bool {
        for c in 0..pattern.len() {
            if pattern[r][c] && !seen[c] {
                seen[c] = true;
                if row_of[c].is_none_or(|other| augment(other, pattern, seen, row_of)) {
                    row_of[c] = Some(r);
                    return true;
                }
            }
        }
        false
    }
    for r in 0..n {
        if !augment(r, pattern, &mut vec![false; n], &mut row_of) {
            return None;
        }
    }
    let row_of: Vec<usize> = row_of.into_iter().map(|r| r.expect("perfect matching")).collect();
    // Tarjan: components come out after every component they need.
    struct Tarjan {
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        components: Vec<Vec<usize>>,
    }
    fn visit(c: usize, t: &mut Tarjan, needs: &dyn Fn(usize) -> Vec<usize>) {
        t.index[c] = Some(t.next);
        t.low[c] = t.next;
        t.next += 1;
        t.stack.push(c);
        t.on_stack[c] = true;
        for d in needs(c) {
            match t.index[d] {
                None => {
                    visit(d, t, needs);
                    t.low[c] = t.low[c].min(t.low[d]);
                }
                Some(i) if t.on_stack[d] => t.low[c] = t.low[c].min(i),
                Some(_) => {}
            }
        }
        if Some(t.low[c]) == t.index[c] {
            let mut component = Vec::new();
            while let Some(d) = t.stack.pop() {
                t.on_stack[d] = false;
                component.push(d);
                if d == c {
                    break;
                }
            }
            component.sort_unstable();
            t.components.push(component);
        }
    }
    let mut t = Tarjan {
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        components: Vec::new(),
    };
    // Column c needs column d if c's row has a nonzero in column d.
    let needs_list = |c: usize| -> Vec<usize> { (0..n).filter(|&d| d != c && pattern[row_of[c]][d]).collect() };
    for c in 0..n {
        if t.index[c].is_none() {
            visit(c, &mut t, &needs_list);
        }
    }
    Some(
        t.components
            .into_iter()
            .map(|cols| {
                let mut rows: Vec<usize> = cols.iter().map(|&c| row_of[c]).collect();
                rows.sort_unstable();
                (rows, cols)
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::block_triangular;

    fn pattern(rows: &[&str]) -> Vec<Vec<bool>> {
        rows.iter().map(|r| r.chars().map(|c| c == 'x').collect()).collect()
    }

    /// Every block's rows are zero outside its columns and earlier blocks'.
    fn check(p: &[Vec<bool>], blocks: &[(Vec<usize>, Vec<usize>)]) {
        let mut solved: Vec<usize> = Vec::new();
        let mut rows_seen: Vec<usize> = Vec::new();
        for (rows, cols) in blocks {
            assert_eq!(rows.len(), cols.len());
            for &r in rows {
                for c in 0..p.len() {
                    if p[r][c] {
                        assert!(
                            cols.contains(&c) || solved.contains(&c),
                            "row {r} needs column {c} too early"
                        );
                    }
                }
            }
            solved.extend(cols);
            rows_seen.extend(rows);
        }
        solved.sort_unstable();
        rows_seen.sort_unstable();
        assert_eq!(solved, (0..p.len()).collect::<Vec<_>>());
        assert_eq!(rows_seen, (0..p.len()).collect::<Vec<_>>());
    }

    #[test]
    fn a_spherical_wrist_splits_into_arm_and_wrist() {
        // Linear rows: the wrist joints do not move the wrist centre.
        let p = pattern(&["xxx...", "xxx...", ".xx...", "xxxxxx", "xxxxxx", "xxxxxx"]);
        let blocks = block_triangular(&p).unwrap();
        check(&p, &blocks);
        assert_eq!(
            blocks,
            vec![(vec![0, 1, 2], vec![0, 1, 2]), (vec![3, 4, 5], vec![3, 4, 5])]
        );
    }

    #[test]
    fn permuted_triangular_and_full_patterns() {
        // Lower triangular after permutation: 1 x 1 blocks.
        let p = pattern(&["..x", "x.x", "xxx"]);
        let blocks = block_triangular(&p).unwrap();
        check(&p, &blocks);
        assert_eq!(blocks.len(), 3);
        // Full: one block.
        let p = pattern(&["xx", "xx"]);
        assert_eq!(block_triangular(&p).unwrap().len(), 1);
        // A zero column: structurally singular.
        assert_eq!(block_triangular(&pattern(&["x.", "x."])), None);
    }
}
