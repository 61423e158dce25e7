//! RK4 for a state `[head.., tail..]` whose tail derivative is sparse: the adaptation laws
//! (25) and (42) move only the parameters of the rules that fire, a handful out of `m`.

/// The tail slots whose derivative a step has written so far, as a list and a mark per slot.
/// A slot `i` stands for entry `i` of every tail group (rule `i` of `theta_f` and `theta_g`).
#[derive(Clone, Debug)]
pub struct Touched {
    list: Vec<usize>,
    mark: Vec<bool>,
}

impl Touched {
    /// Room for `len` slots.
    pub fn new(len: usize) -> Self {
        Self {
            list: Vec::with_capacity(len),
            mark: vec![false; len],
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

    /// The marked slots, in the order they were first marked.
    #[inline]
    pub fn indices(&self) -> &[usize] {
        &self.list
    }

    /// Unmarks every entry.
    #[inline]
    pub fn clear(&mut self) {
        for &i in &self.list {
            self.mark[i] = false;
        }
        self.list.clear();
    }
}

/// Classical RK4, `y_{k+1} = y_k + dt/6 (k1 + 2 k2 + 2 k3 + k4)`, on a state
/// `[head.., group 0.., group 1.., ..]` whose first `head` components have a dense derivative
/// and whose tail is `groups` groups of `slots` entries with a derivative that is zero except
/// at the slots the right-hand side marks in [`Touched`].
///
/// The right-hand side `f(stage, t, y, dy, touched)` writes every head entry of `dy`, and for
/// each slot it marks may write that slot of every group; every other tail entry of `dy` is
/// zero on entry and must stay so. The result is bit for bit that of [`super::Rk4`] with
/// zeros written in the unmarked entries, at a cost that grows with the marked slots, not
/// with the tail.
///
/// Between steps the caller may change the entries of the slots in [`Self::touched`] (to
/// clamp them, say); any other change of the tail needs [`Self::resync`].
#[derive(Clone, Debug)]
pub struct SparseTailRk4 {
    head: usize,
    groups: usize,
    slots: usize,
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
    touched: Touched,
    synced: bool,
}

impl SparseTailRk4 {
    /// Buffers for `head` dense components followed by `groups` groups of `slots`.
    pub fn new(head: usize, groups: usize, slots: usize) -> Self {
        let len = head + groups * slots;
        Self {
            head,
            groups,
            slots,
            k: std::array::from_fn(|_| vec![0.0; len]),
            tmp: vec![0.0; len],
            touched: Touched::new(slots),
            synced: false,
        }
    }

    /// The index in the state of `slot` of `group`.
    #[inline]
    pub fn index(&self, group: usize, slot: usize) -> usize {
        self.head + group * self.slots + slot
    }

    /// The tail slots the last step moved.
    pub fn touched(&self) -> &[usize] {
        self.touched.indices()
    }

    /// Forgets what the stage buffers know of the tail, after the caller changed it freely.
    pub fn resync(&mut self) {
        self.synced = false;
    }

    /// Advances `y` from `t` to `t + dt`; stage 0 is evaluated on `y` itself.
    #[inline]
    pub fn step<F>(&mut self, t: f64, dt: f64, y: &mut [f64], mut f: F)
    where
        F: FnMut(usize, f64, &[f64], &mut [f64], &mut Touched),
    {
        self.begin(y);
        let half = 0.5 * dt;
        f(0, t, y, &mut self.k[0], &mut self.touched);
        self.stage_state(y, 0, half);
        f(1, t + half, &self.tmp, &mut self.k[1], &mut self.touched);
        self.stage_state(y, 1, half);
        f(2, t + half, &self.tmp, &mut self.k[2], &mut self.touched);
        self.stage_state(y, 2, dt);
        f(3, t + dt, &self.tmp, &mut self.k[3], &mut self.touched);
        let sixth = dt / 6.0;
        let [k1, k2, k3, k4] = &self.k;
        let combine = |i: usize| sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        for (i, yi) in y[..self.head].iter_mut().enumerate() {
            *yi += combine(i);
        }
        for &s in &self.touched.list {
            for g in 0..self.groups {
                let i = self.head + g * self.slots + s;
                y[i] += combine(i);
            }
        }
    }

    /// Restores the invariant of the stage buffers: zero tail derivatives and a stage state
    /// equal to `y` in the tail.
    fn begin(&mut self, y: &[f64]) {
        if !self.synced {
            self.tmp.copy_from_slice(y);
            for k in &mut self.k {
                k.fill(0.0);
            }
            self.touched.clear();
            self.synced = true;
            return;
        }
        for &s in &self.touched.list {
            for g in 0..self.groups {
                let i = self.head + g * self.slots + s;
                self.tmp[i] = y[i];
                for k in &mut self.k {
                    k[i] = 0.0;
                }
            }
        }
        self.touched.clear();
    }

    /// `tmp = y + c k_stage` on the head and the slots marked so far (a slot marked in an
    /// earlier stage but not this one gets `y + c 0 = y` back).
    #[inline]
    fn stage_state(&mut self, y: &[f64], stage: usize, c: f64) {
        let k = &self.k[stage];
        let h = self.head;
        for ((t, &yi), &ki) in self.tmp[..h].iter_mut().zip(&y[..h]).zip(&k[..h]) {
            *t = yi + c * ki;
        }
        for &s in &self.touched.list {
            for g in 0..self.groups {
                let i = h + g * self.slots + s;
                self.tmp[i] = y[i] + c * k[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Rk4;
    use super::*;
    use crate::rng::uniform_pm1;

    /// A head oscillator driving two tail groups of five slots in which a moving window of
    /// two slots is active.
    fn rhs(t: f64, y: &[f64], dy: &mut [f64], mut mark: impl FnMut(usize)) {
        dy[0] = y[1];
        dy[1] = -y[0] - 0.1 * y[1];
        let at = ((y[0] + 1.5) * 5.0 / 3.0).clamp(0.0, 3.0) as usize;
        for s in [at, at + 1] {
            dy[2 + s] = (t + y[0]) * y[2 + s].cos();
            dy[7 + s] = y[1] - y[7 + s];
            mark(s);
        }
    }

    #[test]
    fn matches_the_dense_scheme_bit_for_bit() {
        let len = 12;
        let mut y0: Vec<f64> = (0..len).map(|i| uniform_pm1(3, 0, i as u64)).collect();
        y0[0] = 1.2;
        let (mut dense, mut sparse) = (y0.clone(), y0.clone());
        let mut rk = Rk4::new(len);
        let mut sk = SparseTailRk4::new(2, 2, 5);
        let dt = 0.01;
        for n in 0..2000 {
            let t = n as f64 * dt;
            rk.step(t, dt, &mut dense, |_, t, y, dy| {
                dy.fill(0.0);
                rhs(t, y, dy, |_| {});
            });
            sk.step(t, dt, &mut sparse, |_, t, y, dy, touched| {
                rhs(t, y, dy, |i| touched.mark(i));
            });
            // The caller may clamp what the step touched.
            for &s in sk.touched() {
                for g in 0..2 {
                    let i = sk.index(g, s);
                    sparse[i] = sparse[i].clamp(-2.0, 2.0);
                }
            }
            for v in &mut dense[2..] {
                *v = v.clamp(-2.0, 2.0);
            }
            assert!(sk.touched().len() <= 4);
        }
        assert_eq!(dense, sparse);
        let moved = (2..len).filter(|&i| sparse[i] != y0[i]).count();
        assert!(moved >= 8, "only {moved} tail entries moved");
    }

    #[test]
    fn resync_picks_up_outside_changes() {
        let mut sk = SparseTailRk4::new(1, 1, 2);
        let mut y = vec![0.0, 1.0, 2.0];
        let f = |_: usize, _: f64, y: &[f64], dy: &mut [f64], t: &mut Touched| {
            dy[0] = 1.0;
            dy[2] = y[2];
            t.mark(1);
        };
        sk.step(0.0, 0.1, &mut y, f);
        y[2] = 10.0;
        sk.resync();
        sk.step(0.1, 0.1, &mut y, f);
        let growth = 1.0 + 0.1 + 0.01 / 2.0 + 0.001 / 6.0 + 0.0001 / 24.0;
        assert!((y[2] - 10.0 * growth).abs() < 1e-12);
        assert_eq!(y[1], 1.0);
        assert!((y[0] - 0.2).abs() < 1e-15);
    }
}
