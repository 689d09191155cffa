//! The variable-level dependency graph of a system: the Gauss-Seidel order and the algebraic
//! loops.
//!
//! Nodes are the ports `component.variable`. Edges are the connections (an output to the inputs
//! it feeds) and each FMU's direct feed-through (an input to the outputs that depend on it, read
//! from `ModelStructure/Outputs`). An output without a `dependencies` attribute depends, by FMI
//! 2.0, on every input of its FMU: that edge is *undeclared*. Many exporters omit the attribute,
//! so a cycle that needs an undeclared edge is only a possible loop; a cycle through declared
//! edges alone is a true algebraic loop, which Jacobi and Gauss-Seidel cannot solve.

use std::collections::HashMap;
use std::fmt;

use model_description::{Causality, ModelDescription};

use fmi_import::AnyFmu;
use ssp::System;

/// A true algebraic loop: ports `component.variable` in cycle order, from an output back to it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AlgebraicLoop {
    /// The ports on the cycle, the first repeated at the end.
    pub ports: Vec<String>,
}

impl fmt::Display for AlgebraicLoop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.ports.join(" -> "))
    }
}

/// Direct feed-through of one FMU: for each output, the inputs it depends on and whether the
/// modelDescription says so (`true`) or leaves `dependencies` absent (`false`, every input).
fn feedthrough(description: &ModelDescription) -> Vec<(String, Vec<String>, bool)> {
    let variables = &description.model_variables;
    let inputs: Vec<&str> = variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    description
        .model_structure
        .outputs
        .iter()
        .filter_map(|unknown| {
            let output = variables.get((unknown.index as usize).checked_sub(1)?)?;
            let (on, declared) = match &unknown.dependencies {
                None => (inputs.iter().map(|s| s.to_string()).collect(), false),
                Some(list) => (
                    list.iter()
                        .filter_map(|&i| variables.get((i as usize).checked_sub(1)?))
                        .filter(|v| v.causality == Causality::Input)
                        .map(|v| v.name.clone())
                        .collect(),
                    true,
                ),
            };
            Some((output.name.clone(), on, declared))
        })
        .collect()
}

/// The port graph: `edges[p]` = (q, declared) for every edge p → q.
struct PortGraph {
    names: Vec<String>,
    component: Vec<usize>,
    edges: Vec<Vec<(usize, bool)>>,
}

impl PortGraph {
    fn new(system: &System, fmus: &[AnyFmu]) -> PortGraph {
        let mut graph = PortGraph {
            names: Vec::new(),
            component: Vec::new(),
            edges: Vec::new(),
        };
        let mut index: HashMap<(usize, String), usize> = HashMap::new();
        let mut node = |graph: &mut PortGraph, c: usize, variable: &str| {
            *index.entry((c, variable.to_owned())).or_insert_with(|| {
                graph
                    .names
                    .push(format!("{}.{variable}", system.components[c].name));
                graph.component.push(c);
                graph.edges.push(Vec::new());
                graph.names.len() - 1
            })
        };
        let component_of = |name: &str| system.components.iter().position(|c| c.name == name);
        for connection in &system.connections {
            let (Some(start), Some(end)) = (
                connection.start_element.as_deref().and_then(component_of),
                connection.end_element.as_deref().and_then(component_of),
            ) else {
                continue;
            };
            let from = node(&mut graph, start, &connection.start_connector);
            let to = node(&mut graph, end, &connection.end_connector);
            graph.edges[from].push((to, true));
        }
        for (c, fmu) in fmus.iter().enumerate().take(system.components.len()) {
            for (output, inputs, declared) in feedthrough(fmu.description()) {
                for input in inputs {
                    // Only ports that take part in a connection can close a loop.
                    let (Some(&from), Some(&to)) = (
                        index.get(&(c, input.clone())),
                        index.get(&(c, output.clone())),
                    ) else {
                        continue;
                    };
                    graph.edges[from].push((to, declared));
                }
            }
        }
        graph
    }

    /// One cycle through edges accepted by `use_edge`, if any (iterative depth-first search).
    fn find_cycle(&self, use_edge: impl Fn(bool) -> bool) -> Option<Vec<usize>> {
        #[derive(Clone, Copy, PartialEq)]
        enum Mark {
            New,
            OnPath,
            Done,
        }
        let n = self.names.len();
        let mut mark = vec![Mark::New; n];
        for root in 0..n {
            if mark[root] != Mark::New {
                continue;
            }
            let mut path: Vec<(usize, usize)> = vec![(root, 0)];
            mark[root] = Mark::OnPath;
            while let Some(&mut (p, ref mut next)) = path.last_mut() {
                let Some(&(q, declared)) = self.edges[p].get(*next) else {
                    mark[p] = Mark::Done;
                    path.pop();
                    continue;
                };
                *next += 1;
                if !use_edge(declared) {
                    continue;
                }
                match mark[q] {
                    Mark::OnPath => {
                        let at = path.iter().position(|&(r, _)| r == q).expect("on path");
                        let mut cycle: Vec<usize> = path[at..].iter().map(|&(r, _)| r).collect();
                        cycle.push(q);
                        return Some(cycle);
                    }
                    Mark::New => {
                        mark[q] = Mark::OnPath;
                        path.push((q, 0));
                    }
                    Mark::Done => {}
                }
            }
        }
        None
    }
}

/// The true algebraic loops of the system (through declared dependencies only), one cycle per
/// call: `None` when there is none. Cycles that need an undeclared dependency (an output without
/// `dependencies`) are not reported.
pub fn algebraic_loop(system: &System, fmus: &[AnyFmu]) -> Option<AlgebraicLoop> {
    let graph = PortGraph::new(system, fmus);
    let cycle = graph.find_cycle(|declared| declared)?;
    // Start the cycle at an output (the start of a connection) for a readable message.
    let mut ports: Vec<String> = cycle[..cycle.len() - 1]
        .iter()
        .map(|&p| graph.names[p].clone())
        .collect();
    let start = (0..ports.len())
        .find(|&i| graph.component[cycle[i]] != graph.component[cycle[(i + 1) % ports.len()]])
        .unwrap_or(0);
    ports.rotate_left(start);
    ports.push(ports[0].clone());
    Some(AlgebraicLoop { ports })
}

/// Component indices in stepping order: each after the components that feed it, where possible.
///
/// A cycle of components is opened at the first component (in SSD order) none of whose connected
/// outputs depends directly on an input fed from a component not yet placed, by the
/// ModelStructure `dependencies`; stepping it first uses its older inputs, but nothing it passes
/// on depends on them. Failing that (a true algebraic loop, or undeclared dependencies), the
/// first unplaced component.
pub fn gauss_seidel_order(system: &System, fmus: &[AnyFmu]) -> Vec<usize> {
    let n = system.components.len();
    let index_of = |name: &str| system.components.iter().position(|c| c.name == name);
    // producers[i]: (producer, connector of i it feeds).
    let mut producers: Vec<Vec<(usize, String)>> = vec![Vec::new(); n];
    for connection in &system.connections {
        if let (Some(start), Some(end)) = (
            connection.start_element.as_deref().and_then(index_of),
            connection.end_element.as_deref().and_then(index_of),
        ) && start != end
        {
            producers[end].push((start, connection.end_connector.clone()));
        }
    }
    let feedthrough: Vec<Vec<(String, Vec<String>, bool)>> =
        fmus.iter().map(|f| feedthrough(f.description())).collect();
    // Does some output of component i that feeds another component depend directly on its
    // input `input`?
    let passes_on = |i: usize, output: &str| {
        system.connections.iter().any(|c| {
            c.start_element.as_deref() == Some(system.components[i].name.as_str())
                && c.start_connector == output
                && c.end_element.as_deref() != c.start_element.as_deref()
        })
    };
    let reads_at_once = |i: usize, input: &str| {
        feedthrough.get(i).is_some_and(|outputs| {
            outputs
                .iter()
                .any(|(output, on, _)| on.iter().any(|x| x == input) && passes_on(i, output))
        })
    };
    let mut placed = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let ready = (0..n).find(|&i| !placed[i] && producers[i].iter().all(|(p, _)| placed[*p]));
        let opens = || {
            (0..n).find(|&i| {
                !placed[i]
                    && producers[i]
                        .iter()
                        .filter(|(p, _)| !placed[*p])
                        .all(|(_, input)| !reads_at_once(i, input))
            })
        };
        let chosen = ready
            .or_else(opens)
            .or_else(|| (0..n).find(|&i| !placed[i]))
            .expect("an unplaced component remains");
        placed[chosen] = true;
        order.push(chosen);
    }
    order
}
