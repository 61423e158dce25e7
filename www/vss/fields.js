// The discrete VSS lab's parameter panel.

const n = (c) => c.plant.a.length;
const law = (...kinds) => (c) => kinds.includes(c.controller.kind);

export const LAWS = [
  ['equivalent', 'u_eq (4)'],
  ['gao', 'Gao reaching law'],
  ['sampled_sign', 'sampled u_eq − k sgn σ'],
  ['sampled_sat', 'sampled u_eq − k sat(σ/φ)'],
];

export const VSS_FIELDS = [
  {
    title: 'Plant and surface',
    fields: [
      { path: 'period', label: 'T', unit: 's', kind: 'number', title: 'sampling period' },
      { path: 'steps', label: 'steps', kind: 'integer' },
      { path: 'surface.sliding_poles.0', label: 'pole 1', unit: '1/s', kind: 'number', title: 'a pole of the sliding motion (Ackermann)' },
      { path: 'surface.sliding_poles.1', label: 'pole 2', unit: '1/s', kind: 'number', visible: (c) => n(c) > 2 },
      { path: 'surface.sliding_poles.2', label: 'pole 3', unit: '1/s', kind: 'number', visible: (c) => n(c) > 3 },
      { path: 'x0.0', label: 'x<sub>1</sub>(0)', kind: 'number' },
      { path: 'x0.1', label: 'x<sub>2</sub>(0)', kind: 'number' },
      { path: 'x0.2', label: 'x<sub>3</sub>(0)', kind: 'number', visible: (c) => n(c) > 2 },
      { path: 'x0.3', label: 'x<sub>4</sub>(0)', kind: 'number', visible: (c) => n(c) > 3 },
    ],
  },
  {
    title: 'Controller (charted)',
    fields: [
      { path: 'controller.kind', label: 'law', kind: 'select', options: LAWS },
      { path: 'controller.q', label: 'q', unit: '1/s', kind: 'number', visible: law('gao') },
      { path: 'controller.eps', label: 'ε', kind: 'number', visible: law('gao') },
      { path: 'controller.k', label: 'k', kind: 'number', visible: law('sampled_sign', 'sampled_sat') },
      { path: 'controller.boundary', label: 'φ', kind: 'number', visible: law('sampled_sat') },
      { path: 'controller.u_max', label: 'u<sub>max</sub>', kind: 'optional', title: 'amplitude limit; empty for none' },
      { path: 'continuous.k', label: 'k (cont.)', kind: 'number', title: 'switching gain of the continuous run' },
    ],
  },
  {
    title: 'Disturbance d_k',
    fields: [
      { path: 'disturbance.kind', label: 'd', kind: 'select', options: [['none', 'none'], ['constant', 'constant'], ['random', 'random, bounded']] },
      { path: 'disturbance.amplitude', label: 'size', kind: 'number', visible: (c) => c.disturbance.kind !== 'none' },
      { path: 'disturbance.matched', label: 'matched', kind: 'select', options: [['true', 'along B'], ['false', 'along direction']], visible: (c) => c.disturbance.kind !== 'none' },
      { path: 'seed', label: 'seed', kind: 'integer', visible: (c) => c.disturbance.kind === 'random' },
    ],
  },
];
