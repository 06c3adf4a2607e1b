//! The expression type: an interned, canonical, immutable DAG.
//!
//! Invariant: every `Expr` is in canonical form (see `canon`) and hash-consed, so two
//! structurally equal expressions are the same allocation; `==` is a pointer comparison.
//! Children are always built, and so interned, before their parents.

use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::HashSet;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::rc::Rc;

use num_rational::BigRational;

use crate::symbol::Symbol;

/// An exact rational number.
pub type Rational = BigRational;

/// A function of one or two arguments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Func {
    Sin,
    Cos,
    /// The principal arc cosine, in [0, π].
    Acos,
    /// `atan2(y, x)`, the angle of the point (x, y), in (−π, π].
    Atan2,
}

impl Func {
    /// The function's name in the text form, in LaTeX (without backslash) and in Rust.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Acos => "acos",
            Func::Atan2 => "atan2",
        }
    }
}

/// A node of the DAG. Children are compared by identity, which interning makes structural.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum ExprKind {
    Num(Rational),
    Sym(Symbol),
    /// `constant + Σ terms`; terms are not numbers or sums, with distinct non-numeric parts, sorted.
    Add {
        constant: Rational,
        terms: Vec<Expr>,
    },
    /// `coeff · Π factors`; coeff ≠ 0, factors are not numbers or products, with distinct bases,
    /// sorted; a lone factor has coeff ≠ 1 and is not a sum.
    Mul {
        coeff: Rational,
        factors: Vec<Expr>,
    },
    /// `base^exp` with exp ∉ {0, 1} an integer or a half.
    Pow {
        base: Expr,
        exp: Rational,
    },
    Func {
        func: Func,
        args: Vec<Expr>,
    },
}

#[derive(Debug)]
pub(crate) struct Node {
    pub(crate) kind: ExprKind,
    hash: u64,
}

impl PartialEq for Node {
    fn eq(&self, other: &Node) -> bool {
        self.hash == other.hash && self.kind == other.kind
    }
}
impl Eq for Node {}
impl Hash for Node {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u64(self.hash);
    }
}

thread_local! {
    /// Every node built on this thread. Nodes live as long as the thread: the engine's
    /// users (a proc macro, a test) build a bounded number of them.
    static INTERNER: RefCell<HashSet<Rc<Node>>> = RefCell::new(HashSet::new());
}

/// A handle on an interned canonical expression. Cloning is a reference-count increment.
#[derive(Clone)]
pub struct Expr(Rc<Node>);

impl Expr {
    /// Interns a node that is already in canonical form (constructors in `canon` ensure it).
    pub(crate) fn intern(kind: ExprKind) -> Expr {
        let mut h = DefaultHasher::new();
        match &kind {
            ExprKind::Num(r) => (0u8, r).hash(&mut h),
            ExprKind::Sym(s) => (1u8, s).hash(&mut h),
            ExprKind::Add { constant, terms } => {
                (2u8, constant).hash(&mut h);
                terms.iter().for_each(|t| h.write_u64(t.0.hash));
            }
            ExprKind::Mul { coeff, factors } => {
                (3u8, coeff).hash(&mut h);
                factors.iter().for_each(|t| h.write_u64(t.0.hash));
            }
            ExprKind::Pow { base, exp } => (4u8, base.0.hash, exp).hash(&mut h),
            ExprKind::Func { func, args } => {
                (5u8, func).hash(&mut h);
                args.iter().for_each(|t| h.write_u64(t.0.hash));
            }
        }
        let node = Node {
            kind,
            hash: h.finish(),
        };
        INTERNER.with(|set| {
            let mut set = set.borrow_mut();
            if let Some(found) = set.get(&node) {
                return Expr(found.clone());
            }
            let rc = Rc::new(node);
            set.insert(rc.clone());
            Expr(rc)
        })
    }

    pub(crate) fn kind(&self) -> &ExprKind {
        &self.0.kind
    }

    /// A key that identifies this node for memo tables (valid while the expression lives).
    pub(crate) fn id(&self) -> usize {
        Rc::as_ptr(&self.0) as usize
    }

    /// A read-only view of the top node, for walking an expression from outside the crate.
    pub fn view(&self) -> View<'_> {
        match &self.0.kind {
            ExprKind::Num(r) => View::Num(r),
            ExprKind::Sym(s) => View::Sym(s),
            ExprKind::Add { constant, terms } => View::Add { constant, terms },
            ExprKind::Mul { coeff, factors } => View::Mul { coeff, factors },
            ExprKind::Pow { base, exp } => View::Pow { base, exp },
            ExprKind::Func { func, args } => View::Func { func: *func, args },
        }
    }

    /// The number this expression is, if it is one.
    pub fn as_num(&self) -> Option<&Rational> {
        match &self.0.kind {
            ExprKind::Num(r) => Some(r),
            _ => None,
        }
    }

    /// The symbol this expression is, if it is one.
    pub fn as_symbol(&self) -> Option<&Symbol> {
        match &self.0.kind {
            ExprKind::Sym(s) => Some(s),
            _ => None,
        }
    }

    pub fn is_zero(&self) -> bool {
        self.as_num()
            .is_some_and(|r| *r == Rational::from_integer(0.into()))
    }

    /// The node's children, in order.
    pub fn children(&self) -> &[Expr] {
        match &self.0.kind {
            ExprKind::Num(_) | ExprKind::Sym(_) => &[],
            ExprKind::Add { terms, .. } => terms,
            ExprKind::Mul { factors, .. } => factors,
            ExprKind::Pow { base, .. } => std::slice::from_ref(base),
            ExprKind::Func { args, .. } => args,
        }
    }

    fn rank(&self) -> u8 {
        match &self.0.kind {
            ExprKind::Num(_) => 0,
            ExprKind::Sym(_) => 1,
            ExprKind::Pow { .. } => 2,
            ExprKind::Func { .. } => 3,
            ExprKind::Mul { .. } => 4,
            ExprKind::Add { .. } => 5,
        }
    }
}

/// The public shape of an expression's top node.
#[derive(Debug, Clone, Copy)]
pub enum View<'a> {
    Num(&'a Rational),
    Sym(&'a Symbol),
    Add {
        constant: &'a Rational,
        terms: &'a [Expr],
    },
    Mul {
        coeff: &'a Rational,
        factors: &'a [Expr],
    },
    Pow {
        base: &'a Expr,
        exp: &'a Rational,
    },
    Func {
        func: Func,
        args: &'a [Expr],
    },
}

impl PartialEq for Expr {
    fn eq(&self, other: &Expr) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}
impl Eq for Expr {}

impl Hash for Expr {
    fn hash<H: Hasher>(&self, state: &mut H) {
        state.write_u64(self.0.hash);
    }
}

impl Ord for Expr {
    /// A structural total order, independent of hashes and addresses: the canonical term
    /// and factor order, and so the printed order, is the same on every machine.
    fn cmp(&self, other: &Expr) -> Ordering {
        if self == other {
            return Ordering::Equal;
        }
        self.rank()
            .cmp(&other.rank())
            .then_with(|| match (self.kind(), other.kind()) {
                (ExprKind::Num(a), ExprKind::Num(b)) => a.cmp(b),
                (ExprKind::Sym(a), ExprKind::Sym(b)) => a.cmp(b),
                (ExprKind::Pow { base: b1, exp: e1 }, ExprKind::Pow { base: b2, exp: e2 }) => {
                    b1.cmp(b2).then_with(|| e1.cmp(e2))
                }
                (ExprKind::Func { func: f1, args: a1 }, ExprKind::Func { func: f2, args: a2 }) => {
                    f1.cmp(f2).then_with(|| a1.cmp(a2))
                }
                (
                    ExprKind::Mul {
                        coeff: c1,
                        factors: f1,
                    },
                    ExprKind::Mul {
                        coeff: c2,
                        factors: f2,
                    },
                ) => f1.cmp(f2).then_with(|| c1.cmp(c2)),
                (
                    ExprKind::Add {
                        constant: c1,
                        terms: t1,
                    },
                    ExprKind::Add {
                        constant: c2,
                        terms: t2,
                    },
                ) => t1.cmp(t2).then_with(|| c1.cmp(c2)),
                _ => unreachable!("equal ranks have equal kinds"),
            })
    }
}

impl PartialOrd for Expr {
    fn partial_cmp(&self, other: &Expr) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl std::fmt::Debug for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Expr({self})")
    }
}
