//! RK4 for a state `[head.., tail..]` whose tail derivative is sparse: the adaptation laws
//! (25) and (42) move only the parameters of the rules that fire, a handful out of `m`.

/// The tail slots whose derivative a step has written so far, as a list and a mark per slot.
/// A slot `i` stands for entry `i` of every tail group (rule `i` of `theta_f` and `theta_g`).
#[derive(Clone, Debug)]
pub struct Touched {
    list: Vec<usize>,
    mark: Vec<bool>,
    /// Every slot, in order: the list once all are marked at once.
    every: Vec<usize>,
    /// True when [`Self::mark_first`] marked every slot (the marks are not kept then).
    all: bool,
}

impl Touched {
    /// Room for `len` slots.
    pub fn new(len: usize) -> Self {
        Self {
            list: Vec::with_capacity(len),
            mark: vec![false; len],
            every: (0..len).collect(),
            all: false,
        }
    }

    /// Notes that the derivative of slot `i` may be non-zero in every group.
    #[inline]
    pub fn mark(&mut self, i: usize) {
        if !self.mark[i] {
            self.mark[i] = true;
            self.list.push(i);
        }
    }

    /// Marks slots `0..n`: with every slot and nothing marked yet, one flag (a dense
    /// regressor marks them all at every stage).
    #[inline]
    pub fn mark_first(&mut self, n: usize) {
        if self.all {
            return;
        }
        if n == self.mark.len() && self.list.is_empty() {
            self.all = true;
            return;
        }
        for i in 0..n {
            self.mark(i);
        }
    }

    /// The marked slots, in the order they were first marked.
    #[inline]
    pub fn indices(&self) -> &[usize] {
        if self.all {
            &self.every
        } else {
            &self.list
        }
    }

    /// Unmarks every entry.
    #[inline]
    pub fn clear(&mut self) {
        self.all = false;
        for &i in &self.list {
            self.mark[i] = false;
        }
        self.list.clear();
    }
}

/// The tail of an RK4 stage state, `y + c k` with `k` the previous stage's derivative, read
/// entry by entry: a right-hand side that reads a few tail entries pays for those alone.
///
/// Outside a step ([`SparseTailRk4::at_rest`]) it is `y` itself.
#[derive(Clone, Copy, Debug)]
pub struct StageTail<'a> {
    y: &'a [f64],
    k: &'a [f64],
    c: f64,
}

impl<'a> StageTail<'a> {
    /// `y + c k`, entry by entry; `y` and `k` have the same length.
    pub fn new(y: &'a [f64], k: &'a [f64], c: f64) -> Self {
        assert_eq!(y.len(), k.len(), "stage tail: y and k differ in length");
        Self { y, k, c }
    }

    /// Entry `i`: `y_i + c k_i`.
    #[inline(always)]
    pub fn at(&self, i: usize) -> f64 {
        self.y[i] + self.c * self.k[i]
    }

    /// Entries `0..out.len()` into `out`, in one loop over the three slices.
    #[inline(always)]
    pub fn gather(&self, out: &mut [f64]) {
        let n = out.len();
        for ((o, &y), &k) in out.iter_mut().zip(&self.y[..n]).zip(&self.k[..n]) {
            *o = y + self.c * k;
        }
    }

    /// The first `mid` entries and the rest.
    #[inline]
    pub fn split_at(self, mid: usize) -> (Self, Self) {
        let (ya, yb) = self.y.split_at(mid);
        let (ka, kb) = self.k.split_at(mid);
        let c = self.c;
        (Self { y: ya, k: ka, c }, Self { y: yb, k: kb, c })
    }
}

/// The head of an RK4 stage state, `y + c k` with `k` the previous stage's head derivative,
/// formed where it is read: the right-hand side computes it itself, so it does not pass
/// through memory on the way from one stage to the next.
#[derive(Clone, Copy, Debug)]
pub struct StageHead<'a, const H: usize> {
    y: &'a [f64; H],
    k: &'a [f64; H],
    c: f64,
}

impl<'a, const H: usize> StageHead<'a, H> {
    /// `y + c k`.
    pub fn new(y: &'a [f64; H], k: &'a [f64; H], c: f64) -> Self {
        Self { y, k, c }
    }

    /// The stage state's head, `y_i + c k_i`.
    #[inline(always)]
    pub fn get(&self) -> [f64; H] {
        std::array::from_fn(|i| self.y[i] + self.c * self.k[i])
    }
}

/// Classical RK4, `y_{k+1} = y_k + dt/6 (k1 + 2 k2 + 2 k3 + k4)`, on a state
/// `[head (H).., group 0.., group 1.., ..]` whose first `H` components have a dense derivative
/// and whose tail is `groups` groups of `slots` entries with a derivative that is zero except
/// at the slots the right-hand side marks in [`Touched`].
///
/// The right-hand side `f(stage, t, head, tail, dhead, dtail, touched)` reads the stage state
/// as its `head` and its [`StageTail`], writes every entry of `dhead`, and for each slot it
/// marks may write that slot of every group of `dtail`; every other entry of `dtail` is zero
/// on entry and must stay so. The result is bit for bit that of [`super::Rk4`] with zeros
/// written in the unmarked entries, at a cost that grows with the tail entries read and the
/// marked slots, not with the tail.
///
/// Between steps the caller may change the tail freely (to clamp it, say): it is read from `y`
/// at every stage.
#[derive(Clone, Debug)]
pub struct SparseTailRk4<const H: usize> {
    groups: usize,
    slots: usize,
    /// Head derivatives of the four stages.
    kh: [[f64; H]; 4],
    /// Tail derivatives of the four stages, zero outside the slots marked in this step.
    kt: [Vec<f64>; 4],
    /// A zero head and tail, for stage 0 and [`Self::at_rest`].
    zero_head: [f64; H],
    zeros: Vec<f64>,
    touched: Touched,
    /// True after a dense step: the tail derivatives hold its values, and a sparse step
    /// zeroes them before it starts.
    stale: bool,
}

impl<const H: usize> SparseTailRk4<H> {
    /// Buffers for `H` dense components followed by `groups` groups of `slots`.
    pub fn new(groups: usize, slots: usize) -> Self {
        let tail = groups * slots;
        Self {
            groups,
            slots,
            kh: [[0.0; H]; 4],
            kt: std::array::from_fn(|_| vec![0.0; tail]),
            zero_head: [0.0; H],
            zeros: vec![0.0; tail],
            touched: Touched::new(slots),
            stale: false,
        }
    }

    /// The index in the state of `slot` of `group`.
    #[inline]
    pub fn index(&self, group: usize, slot: usize) -> usize {
        H + group * self.slots + slot
    }

    /// The tail slots the last step moved.
    pub fn touched(&self) -> &[usize] {
        self.touched.indices()
    }

    /// `y` as a stage state, head and tail, for an evaluation outside a step.
    pub fn at_rest<'a>(&'a self, y: &'a [f64]) -> (StageHead<'a, H>, StageTail<'a>) {
        let (head, tail) = y.split_at(H);
        let head = head.try_into().expect("state shorter than its head");
        (
            StageHead::new(head, &self.zero_head, 0.0),
            StageTail::new(tail, &self.zeros, 0.0),
        )
    }

    /// Advances `y` from `t` to `t + dt`; stage 0 is evaluated on `y` itself. With `dense`
    /// the right-hand side marks every slot and writes the whole tail derivative at every
    /// stage, and the whole tail is updated in one loop, its derivatives left as they are (the
    /// next dense step overwrites them, a sparse one zeroes them first). Pass a constant: the
    /// caller's compiled step then holds one of the two.
    ///
    /// Each updated tail entry of group `g` is clamped into `bounds[g]` (the box the
    /// projection keeps the parameters in, so RK4's overshoot of a bound does not stay); the
    /// result is false when an updated entry was not finite before its clamp.
    #[inline]
    pub fn step<F>(
        &mut self,
        t: f64,
        dt: f64,
        y: &mut [f64],
        dense: bool,
        bounds: &[[f64; 2]],
        mut f: F,
    ) -> bool
    where
        F: FnMut(usize, f64, StageHead<H>, StageTail, &mut [f64; H], &mut [f64], &mut Touched),
    {
        self.begin(dense);
        let half = 0.5 * dt;
        let (yh, yt) = y.split_at_mut(H);
        let yh: &mut [f64; H] = yh.try_into().expect("state shorter than its head");
        let [kh1, kh2, kh3, kh4] = &mut self.kh;
        let [kt1, kt2, kt3, kt4] = &mut self.kt;
        let touched = &mut self.touched;
        let (yt0, yh0): (&[f64], &[f64; H]) = (yt, yh);
        f(
            0,
            t,
            StageHead::new(yh0, &self.zero_head, 0.0),
            StageTail::new(yt0, &self.zeros, 0.0),
            kh1,
            kt1,
            touched,
        );
        f(
            1,
            t + half,
            StageHead::new(yh0, kh1, half),
            StageTail::new(yt0, kt1, half),
            kh2,
            kt2,
            touched,
        );
        f(
            2,
            t + half,
            StageHead::new(yh0, kh2, half),
            StageTail::new(yt0, kt2, half),
            kh3,
            kt3,
            touched,
        );
        f(
            3,
            t + dt,
            StageHead::new(yh0, kh3, dt),
            StageTail::new(yt0, kt3, dt),
            kh4,
            kt4,
            touched,
        );
        let sixth = dt / 6.0;
        for i in 0..H {
            yh[i] += sixth * (kh1[i] + 2.0 * (kh2[i] + kh3[i]) + kh4[i]);
        }
        // Equal lengths, so one bounds check covers the five entries. The stage derivatives
        // are zeroed as they are used, which restores the invariant for the next step.
        let n = yt.len();
        let (k1, k2, k3, k4) = (&mut kt1[..n], &mut kt2[..n], &mut kt3[..n], &mut kt4[..n]);
        let bounds = &bounds[..self.groups];
        let mut finite = true;
        if dense {
            // Every slot moved (a dense regressor): the plain update of the whole tail, group
            // by group.
            let m = self.slots;
            for (g, &[lo, hi]) in bounds.iter().enumerate() {
                let r = g * m..(g + 1) * m;
                let (y, a, b, c, d) = (
                    &mut yt[r.clone()],
                    &k1[r.clone()],
                    &k2[r.clone()],
                    &k3[r.clone()],
                    &k4[r],
                );
                for i in 0..m {
                    let v = y[i] + sixth * (a[i] + 2.0 * (b[i] + c[i]) + d[i]);
                    finite &= v.is_finite();
                    y[i] = v.clamp(lo, hi);
                }
            }
            self.stale = true;
            return finite;
        }
        for &s in &touched.list {
            for (g, &[lo, hi]) in bounds.iter().enumerate() {
                let i = g * self.slots + s;
                let v = yt[i] + sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
                finite &= v.is_finite();
                yt[i] = v.clamp(lo, hi);
                (k1[i], k2[i], k3[i], k4[i]) = (0.0, 0.0, 0.0, 0.0);
            }
        }
        finite
    }

    /// Starts a step: no slot is marked yet, and for a sparse step the tail derivatives are
    /// zero (the last sparse step zeroed what it wrote; after a dense one, all are zeroed).
    fn begin(&mut self, dense: bool) {
        self.touched.clear();
        if !dense && self.stale {
            for k in &mut self.kt {
                k.fill(0.0);
            }
            self.stale = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Rk4;
    use super::*;
    use crate::rng::uniform_pm1;

    /// A head oscillator driving two tail groups of five slots in which a moving window of
    /// two slots is active; `tail(i)` reads entry `i` of the tail.
    fn rhs(
        t: f64,
        head: &[f64],
        tail: impl Fn(usize) -> f64,
        dhead: &mut [f64],
        dtail: &mut [f64],
        mut mark: impl FnMut(usize),
    ) {
        dhead[0] = head[1];
        dhead[1] = -head[0] - 0.1 * head[1];
        let at = ((head[0] + 1.5) * 5.0 / 3.0).clamp(0.0, 3.0) as usize;
        for s in [at, at + 1] {
            dtail[s] = (t + head[0]) * tail(s).cos();
            dtail[5 + s] = head[1] - tail(5 + s);
            mark(s);
        }
    }

    #[test]
    fn matches_the_dense_scheme_bit_for_bit() {
        matches_rk4(|_| false);
    }

    #[test]
    fn its_whole_tail_update_matches_the_dense_scheme_bit_for_bit() {
        matches_rk4(|_| true);
    }

    #[test]
    fn marking_every_slot_at_once_lists_each_once() {
        let mut t = Touched::new(4);
        t.mark_first(4);
        t.mark(2);
        t.mark_first(4);
        assert_eq!(t.indices(), &[0, 1, 2, 3]);
        t.clear();
        assert!(t.indices().is_empty());
        t.mark(2);
        t.mark_first(4);
        assert_eq!(t.indices(), &[2, 0, 1, 3]);
        t.clear();
        t.mark_first(2);
        assert_eq!(t.indices(), &[0, 1]);
        t.clear();
        t.mark(3);
        assert_eq!(t.indices(), &[3]);
    }

    #[test]
    fn whole_and_sparse_steps_mix_bit_for_bit() {
        // A sparse step after a whole one must not see the derivatives the whole one left.
        matches_rk4(|n| n % 3 == 0);
    }

    /// The sparse scheme against [`Rk4`]; on the steps `n` with `whole(n)`, the right-hand
    /// side marks and writes every slot and the step updates the whole tail.
    fn matches_rk4(whole_at: fn(usize) -> bool) {
        let len = 12;
        let mut y0: Vec<f64> = (0..len).map(|i| uniform_pm1(3, 0, i as u64)).collect();
        y0[0] = 1.2;
        let (mut dense, mut sparse) = (y0.clone(), y0.clone());
        let mut rk = Rk4::new(len);
        let mut sk = SparseTailRk4::<2>::new(2, 5);
        let dt = 0.01;
        for n in 0..2000 {
            let t = n as f64 * dt;
            let whole = whole_at(n);
            rk.step(t, dt, &mut dense, |_, t, y, dy| {
                dy.fill(0.0);
                let (dh, dt) = dy.split_at_mut(2);
                rhs(t, &y[..2], |i| y[2 + i], dh, dt, |_| {});
            });
            let in_box = sk.step(
                t,
                dt,
                &mut sparse,
                whole,
                &[[-2.0, 2.0]; 2],
                |_, t, head, tail, dh, dt, touched| {
                    if whole {
                        touched.mark_first(5);
                        dt.fill(0.0);
                    }
                    rhs(t, &head.get(), |i| tail.at(i), dh, dt, |i| touched.mark(i));
                },
            );
            assert!(in_box);
            // The step clamps what it touched into the box; the plain scheme clamps it all.
            for v in &mut dense[2..] {
                *v = v.clamp(-2.0, 2.0);
            }
            assert!(sk.touched().len() <= if whole { 5 } else { 4 });
        }
        assert_eq!(dense, sparse);
        let moved = (2..len).filter(|&i| sparse[i] != y0[i]).count();
        assert!(moved >= 8, "only {moved} tail entries moved");
    }

    #[test]
    fn sees_outside_changes_of_the_tail() {
        let mut sk = SparseTailRk4::<1>::new(1, 2);
        let mut y = vec![0.0, 1.0, 2.0];
        let f = |_: usize,
                 _: f64,
                 _: StageHead<1>,
                 tail: StageTail,
                 dh: &mut [f64; 1],
                 dt: &mut [f64],
                 t: &mut Touched| {
            dh[0] = 1.0;
            dt[1] = tail.at(1);
            t.mark(1);
        };
        sk.step(
            0.0,
            0.1,
            &mut y,
            false,
            &[[f64::NEG_INFINITY, f64::INFINITY]],
            f,
        );
        y[2] = 10.0;
        sk.step(
            0.1,
            0.1,
            &mut y,
            false,
            &[[f64::NEG_INFINITY, f64::INFINITY]],
            f,
        );
        let growth = 1.0 + 0.1 + 0.01 / 2.0 + 0.001 / 6.0 + 0.0001 / 24.0;
        assert!((y[2] - 10.0 * growth).abs() < 1e-12);
        assert_eq!(y[1], 1.0);
        assert!((y[0] - 0.2).abs() < 1e-15);
        let (head, tail) = sk.at_rest(&y);
        assert_eq!((head.get(), tail.at(1)), ([y[0]], y[2]));
    }
}
