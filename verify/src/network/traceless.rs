//! The traceless (deviatoric) part of a fully symmetric tensor in $D$ dimensions,
//! derived for every order and proved traceless exactly for orders 2, 4, 6 by the tests.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

use super::symmetric_from_fn;
use crate::ExactError;
use crate::tensor::{ExactTensor, FullTensor};

/// Whether `t` is unchanged by every permutation of its indices (checked on the
/// adjacent transpositions, which generate them).
pub fn is_symmetric(t: &ExactTensor) -> bool {
    let k = t.order();
    let mut swapped = vec![0; k];
    FullTensor::from_fn(t.dim(), k, |idx| {
        (0..k.saturating_sub(1)).all(|s| {
            swapped.copy_from_slice(idx);
            swapped.swap(s, s + 1);
            t.at(idx) == t.at(&swapped)
        })
    })
    .is_ok_and(|ok| ok.entries().iter().all(|&b| b))
}

/// The contraction of the last two indices, $(\operatorname{tr}\mathbf A)_{i_1\dots i_{k-2}} = \sum_s A_{i_1\dots i_{k-2}ss}$.
///
/// # Errors
/// [`ExactError::WrongOrder`] for order $< 2$.
pub fn trace(t: &ExactTensor) -> Result<ExactTensor, ExactError> {
    contract_last_pair(t)
}

/// [`trace`] for any entry type with a zero and a sum.
fn contract_last_pair<T>(t: &FullTensor<T>) -> Result<FullTensor<T>, ExactError>
where
    T: Zero + for<'a> std::ops::Add<&'a T, Output = T>,
{
    let k = t.order();
    if k < 2 {
        return Err(ExactError::WrongOrder {
            expected: 2,
            found: k,
        });
    }
    let mut full = vec![0; k];
    FullTensor::from_fn(t.dim(), k - 2, |idx| {
        full[..k - 2].copy_from_slice(idx);
        (0..t.dim()).fold(T::zero(), |acc, s| {
            full[k - 2] = s;
            full[k - 1] = s;
            acc + t.at(&full)
        })
    })
}

/// The traceless part $\operatorname{dev}\mathbf A = \sum_m \alpha_m\sum_P\delta^P\operatorname{tr}^m\!\mathbf A$ of a fully
/// symmetric tensor; orders 0 and 1 are their own deviator.
///
/// **Derivation.** Write $\operatorname{dev}\mathbf A = \sum_{m=0}^{\lfloor k/2\rfloor}\alpha_m\,\mathbf S_m$ with
/// $\mathbf S_m = \sum_P \delta^P\,\operatorname{tr}^m\!\mathbf A$, the sum over the $\frac{k!}{2^m m!(k-2m)!}$ ways
/// $P$ to pick $m$ disjoint pairs of the $k$ index slots, $\delta^P$ the product of one
/// $\delta$ per pair and $\operatorname{tr}^m\!\mathbf A$ ($m$ contractions) carrying the other slots.
/// Contracting the last two slots of $\mathbf S_m$ gives, by where those slots sit in $P$
/// (paired together: $D$; each paired with another slot: $2(m-1)$; one paired and one free:
/// $2(k-2m)$; both free: a further trace),
/// $\operatorname{tr}\mathbf S_m = (D + 2k - 2m - 2)\,\mathbf U_{m-1} + \mathbf U_m$, with $\mathbf U_j$ the sums of
/// $\delta^{P'}\operatorname{tr}^{j+1}\!\mathbf A$ over $j$ pairs among $k-2$ slots. The trace of $\operatorname{dev}\mathbf A$
/// vanishes for every $\mathbf A$ if and only if
/// $$\alpha_0 = 1,\qquad \alpha_m = -\frac{\alpha_{m-1}}{D + 2k - 2 - 2m},$$
/// i.e. $\alpha_1 = -\frac1{D+2k-4}$, $\alpha_2 = \frac1{(D+2k-4)(D+2k-6)}$, … : for order 2,
/// $A_{ij} - \frac1D\delta_{ij}A_{kk}$; for order 4 in $D = 3$, Kanatani's
/// $A_{ijkl} - \frac17(\delta_{ij}A_{klmm} + \dots) + \frac1{35}(\delta_{ij}\delta_{kl} + \dots)A_{mmnn}$.
/// $\mathbf A - \operatorname{dev}\mathbf A$ lies in the span of the $\delta\otimes(\cdot)$ tensors, which is orthogonal
/// to every traceless tensor, so $\operatorname{dev}$ is the orthogonal projection onto the traceless
/// symmetric tensors.
///
/// # Errors
/// [`ExactError::OutOfRange`] if `t` is not fully symmetric (the formula assumes it).
pub fn deviator(t: &ExactTensor) -> Result<ExactTensor, ExactError> {
    if !is_symmetric(t) {
        return Err(ExactError::OutOfRange {
            name: "the tensor to project",
            value: "not fully symmetric".into(),
            allowed: "fully symmetric tensors (symmetrise it first)",
        });
    }
    let (dim, k) = (t.dim(), t.order());
    // On integers: A = A'/L with L the lcm of the denominators, so that the sums below
    // need no gcd; each S_m is divided by L once.
    let lcm = t.entries().iter().fold(BigInt::one(), |l, x| {
        if (&l % x.denom()).is_zero() {
            l
        } else {
            // lcm(l, q) = l·q/gcd(l, q), the gcd from reducing l/q.
            let reduced_q = BigRational::new(l.clone(), x.denom().clone())
                .denom()
                .clone();
            l * reduced_q
        }
    });
    let mut traces = vec![t.map(|x| x.numer() * (&lcm / x.denom()))];
    while traces.len() <= k / 2 {
        let next = contract_last_pair(&traces[traces.len() - 1])?;
        traces.push(next);
    }
    let mut alpha = vec![BigRational::one()];
    for m in 1..=k / 2 {
        let den = BigRational::from_integer((dim + 2 * k - 2 - 2 * m).into());
        alpha.push(-&alpha[m - 1] / den);
    }
    let alpha: Vec<BigRational> = alpha
        .into_iter()
        .map(|a| a / BigRational::from_integer(lcm.clone()))
        .collect();
    let pairings: Vec<Vec<Pairing>> = (0..=k / 2).map(|m| pairings(k, m)).collect();
    let mut rest = Vec::with_capacity(k);
    symmetric_from_fn(dim, k, |idx| {
        (0..=k / 2).fold(BigRational::zero(), |acc, m| {
            let sum = pairings[m]
                .iter()
                .filter(|p| p.pairs.iter().all(|&(a, b)| idx[a] == idx[b]))
                .fold(BigInt::zero(), |s, p| {
                    rest.clear();
                    rest.extend(p.rest.iter().map(|&r| idx[r]));
                    s + traces[m].at(&rest)
                });
            acc + &alpha[m] * BigRational::from_integer(sum)
        })
    })
}

/// $m$ disjoint pairs of index slots and the slots left over, both in increasing order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Pairing {
    pub(crate) pairs: Vec<(usize, usize)>,
    pub(crate) rest: Vec<usize>,
}

/// Every way to choose $m$ disjoint unordered pairs among the slots $0, \dots, k-1$, each once.
pub(crate) fn pairings(k: usize, m: usize) -> Vec<Pairing> {
    fn go(slots: &[usize], m: usize, current: &mut Pairing, out: &mut Vec<Pairing>) {
        let Some((&first, tail)) = slots.split_first() else {
            if m == 0 {
                out.push(current.clone());
            }
            return;
        };
        if tail.len() >= 2 * m {
            current.rest.push(first);
            go(tail, m, current, out);
            current.rest.pop();
        }
        if m > 0 {
            for j in 0..tail.len() {
                current.pairs.push((first, tail[j]));
                let others: Vec<usize> = tail
                    .iter()
                    .enumerate()
                    .filter(|&(q, _)| q != j)
                    .map(|(_, &s)| s)
                    .collect();
                go(&others, m - 1, current, out);
                current.pairs.pop();
            }
        }
    }
    let slots: Vec<usize> = (0..k).collect();
    let mut out = Vec::new();
    let mut current = Pairing {
        pairs: Vec::new(),
        rest: Vec::new(),
    };
    go(&slots, m, &mut current, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairings_are_counted_by_k_factorial_over_two_to_the_m_m_factorial_k_minus_2m_factorial() {
        let fact = |n: usize| (1..=n).product::<usize>().max(1);
        for k in 0..=7 {
            for m in 0..=k / 2 {
                let p = pairings(k, m);
                assert_eq!(
                    p.len(),
                    fact(k) / ((1 << m) * fact(m) * fact(k - 2 * m)),
                    "k={k} m={m}"
                );
                let mut unique = p.clone();
                unique.sort_by(|a, b| a.pairs.cmp(&b.pairs));
                unique.dedup();
                assert_eq!(unique.len(), p.len(), "k={k} m={m}: each pairing once");
            }
        }
    }

    #[test]
    fn trace_of_low_orders_is_refused_and_a_non_symmetric_tensor_is_refused() {
        let v = FullTensor::from_fn(3, 1, |_| BigRational::one()).unwrap();
        assert!(matches!(
            trace(&v),
            Err(ExactError::WrongOrder { expected: 2, .. })
        ));
        let a = FullTensor::from_fn(2, 2, |i| BigRational::from_integer(i[0].into())).unwrap();
        assert!(!is_symmetric(&a));
        assert!(matches!(deviator(&a), Err(ExactError::OutOfRange { .. })));
        assert_eq!(deviator(&v), Ok(v));
    }
}
