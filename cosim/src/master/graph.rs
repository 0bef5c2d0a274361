//! Evaluation order from declared direct feedthrough.
//!
//! Variables are nodes; a connection is an edge output -> input, and a declared dependency of an
//! output on an input of the same model is an edge input -> output. A cycle in that graph is an
//! algebraic loop: no order of get/set calls gives consistent values, so it is an error naming
//! the variables. Otherwise the slaves are ordered for Gauss-Seidel so that, where possible,
//! every slave steps after the slaves it takes inputs from.

use std::collections::HashMap;

use super::description::{Causality, SlaveDescription};

use super::error::ConfigError;
use super::wiring::ResolvedConnection;

/// Checks for algebraic loops and returns the Gauss-Seidel order of the slaves.
///
/// Order rule: repeatedly take the first remaining slave (in declaration order) none of whose
/// inputs come from a remaining slave; if every remaining slave has such an input (a feedback
/// loop through a state, which is legal), take the first one whose connected inputs from
/// remaining slaves do not feed through to its outputs, since delaying those inputs by one step
/// is what a co-simulation does anyway; failing that, the first remaining slave.
pub fn evaluation_order(
    models: &[(&str, &SlaveDescription)],
    connections: &[ResolvedConnection],
) -> Result<Vec<usize>, ConfigError> {
    check_algebraic_loops(models, connections)?;
    let feeds_through = |c: &ResolvedConnection| {
        let model = models[c.to.0].1;
        model
            .variables
            .iter()
            .enumerate()
            .any(|(i, v)| v.causality == Causality::Output && model.feeds_through(c.to.1, i))
    };
    let edges: Vec<(usize, usize, bool)> = connections
        .iter()
        .filter(|c| c.from.0 != c.to.0)
        .map(|c| (c.from.0, c.to.0, feeds_through(c)))
        .collect();
    let mut remaining: Vec<usize> = (0..models.len()).collect();
    let mut order = Vec::with_capacity(models.len());
    while !remaining.is_empty() {
        let blocked = |s: usize, strong_only: bool| {
            edges.iter().any(|&(from, to, strong)| {
                to == s && remaining.contains(&from) && (strong || !strong_only)
            })
        };
        let pick = remaining
            .iter()
            .position(|&s| !blocked(s, false))
            .or_else(|| remaining.iter().position(|&s| !blocked(s, true)))
            .unwrap_or(0);
        order.push(remaining.remove(pick));
    }
    Ok(order)
}

fn check_algebraic_loops(
    models: &[(&str, &SlaveDescription)],
    connections: &[ResolvedConnection],
) -> Result<(), ConfigError> {
    let mut ids: HashMap<(usize, usize), usize> = HashMap::new();
    let mut nodes: Vec<(usize, usize)> = Vec::new();
    let mut id = |node: (usize, usize), nodes: &mut Vec<(usize, usize)>| {
        *ids.entry(node).or_insert_with(|| {
            nodes.push(node);
            nodes.len() - 1
        })
    };
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for c in connections {
        let (a, b) = (id(c.from, &mut nodes), id(c.to, &mut nodes));
        edges.push((a, b));
    }
    // Feedthrough edges, from each connected input to each connected output of the same slave.
    let inputs: Vec<(usize, usize)> = connections.iter().map(|c| c.to).collect();
    let outputs: Vec<(usize, usize)> = connections.iter().map(|c| c.from).collect();
    for &(slave, input) in &inputs {
        for &(s, output) in outputs.iter().filter(|(s, _)| *s == slave) {
            if models[slave].1.feeds_through(input, output) {
                let (a, b) = (id((slave, input), &mut nodes), id((s, output), &mut nodes));
                if !edges.contains(&(a, b)) {
                    edges.push((a, b));
                }
            }
        }
    }
    let successors: Vec<Vec<usize>> = (0..nodes.len())
        .map(|n| edges.iter().filter(|e| e.0 == n).map(|e| e.1).collect())
        .collect();
    // Depth-first search with colours; a grey successor closes a cycle.
    let mut colour = vec![0u8; nodes.len()];
    let mut path: Vec<usize> = Vec::new();
    for start in 0..nodes.len() {
        if let Some(cycle) = find_cycle(start, &successors, &mut colour, &mut path) {
            let name = |n: usize| {
                let (s, v) = nodes[n];
                format!("{}.{}", models[s].0, models[s].1.variables[v].name)
            };
            let mut names: Vec<String> = cycle.iter().map(|&n| name(n)).collect();
            names.push(name(cycle[0]));
            return Err(ConfigError::AlgebraicLoop {
                cycle: names.join(" -> "),
            });
        }
    }
    Ok(())
}

fn find_cycle(
    node: usize,
    successors: &[Vec<usize>],
    colour: &mut [u8],
    path: &mut Vec<usize>,
) -> Option<Vec<usize>> {
    if colour[node] == 2 {
        return None;
    }
    if colour[node] == 1 {
        let start = path.iter().position(|&n| n == node).unwrap_or(0);
        return Some(path[start..].to_vec());
    }
    colour[node] = 1;
    path.push(node);
    for &next in &successors[node] {
        if let Some(cycle) = find_cycle(next, successors, colour, path) {
            return Some(cycle);
        }
    }
    path.pop();
    colour[node] = 2;
    None
}
