// The tracking lab's parameter panel: every field with its unit and the report's symbol.

const isKind = (...kinds) => (c) => kinds.includes(c.controller.kind);
const fuzzy = isKind('fuzzy_known_g', 'fuzzy_unknown_g');
const unknownG = isKind('fuzzy_unknown_g');
const disturbed = (c) => c.disturbance.kind !== 'none';

export const TRACKING_FIELDS = [
  {
    title: 'Controller',
    fields: [
      {
        path: 'controller.kind', label: 'law', kind: 'select',
        options: [
          ['ideal', 'Ideal law (17): true f, g'],
          ['fuzzy_known_g', 'Controller I (27): f unknown'],
          ['fuzzy_unknown_g', 'Controller II (44): f, g unknown'],
        ],
      },
      { path: 'controller.mu', label: 'μ', unit: '1/s', kind: 'number', title: 'mu > 0 of (17), (27), (44)' },
      { path: 'controller.s.0', label: 's<sub>1</sub>', unit: '1/s', kind: 'number', title: 'sliding surface s = [s1 1]' },
      { path: 'controller.gamma_f', label: 'γ<sub>f</sub>', kind: 'number', visible: fuzzy, title: 'adaptation gain of (25)' },
      { path: 'controller.gamma_g', label: 'γ<sub>g</sub>', kind: 'number', visible: unknownG },
      { path: 'controller.theta_f_bounds.0', label: 'θ<sub>f</sub> lower', kind: 'number', visible: fuzzy },
      { path: 'controller.theta_f_bounds.1', label: 'θ<sub>f</sub> upper', kind: 'number', visible: fuzzy },
      { path: 'controller.theta_g_bounds.0', label: 'θ<sub>g</sub> lower', kind: 'number', visible: unknownG },
      { path: 'controller.theta_g_bounds.1', label: 'θ<sub>g</sub> upper', kind: 'number', visible: unknownG },
      { path: 'controller.theta_g0', label: 'θ<sub>g</sub>(0)', kind: 'number', visible: unknownG },
      { path: 'controller.d_f', label: 'd<sub>f</sub>', kind: 'number', visible: fuzzy, title: 'approximation error bound (21)' },
      { path: 'controller.d_g', label: 'd<sub>g</sub>', kind: 'number', visible: unknownG, title: 'approximation error bound (40)' },
      { path: 'controller.g_lower', label: 'g lower', kind: 'number', visible: unknownG },
      { path: 'controller.eps1', label: 'ε<sub>1</sub>', kind: 'number', visible: fuzzy },
      { path: 'controller.eps2', label: 'ε<sub>2</sub>', kind: 'number', visible: fuzzy },
      { path: 'controller.eps3', label: 'ε<sub>3</sub>', kind: 'number', visible: (c) => unknownG(c) || (fuzzy(c) && disturbed(c)) },
      { path: 'controller.eps4', label: 'ε<sub>4</sub>', kind: 'number', visible: (c) => unknownG(c) && disturbed(c) },
      { path: 'controller.d', label: 'd', kind: 'number', visible: (c) => fuzzy(c) && disturbed(c), title: 'disturbance bound (10) in k_s' },
      { path: 'controller.u_max', label: 'u<sub>max</sub>', kind: 'optional', title: 'actuator limit |u| <= u_max; empty for none' },
      {
        path: 'controller.mode', label: 'mode', kind: 'select',
        options: [['continuous', 'continuous'], ['sampled', 'sampled (ZOH)']],
      },
      { path: 'controller.ts', label: 'T<sub>s</sub>', unit: 's', kind: 'number', visible: (c) => c.controller.mode === 'sampled' },
    ],
  },
  {
    title: 'Disturbance η',
    fields: [
      {
        path: 'disturbance.kind', label: 'η', kind: 'select',
        options: [['none', 'off'], ['random', 'random, held'], ['sine', 'sine']],
      },
      { path: 'disturbance.amplitude', label: 'amplitude', unit: 'rad/s²', kind: 'number', visible: disturbed },
      { path: 'disturbance.period', label: 'hold', unit: 's', kind: 'number', visible: (c) => c.disturbance.kind === 'random' },
      { path: 'disturbance.omega', label: 'ω', unit: 'rad/s', kind: 'number', visible: (c) => c.disturbance.kind === 'sine' },
    ],
  },
  {
    title: 'Reference and run',
    fields: [
      {
        path: 'reference.kind', label: 'x<sub>d</sub>', kind: 'select',
        options: [['levels', 'levels → 400/(s²+40s+400)'], ['step', 'step → model'], ['sine', 'sine']],
      },
      { path: 'reference.amplitude', label: 'amplitude', unit: 'rad', kind: 'number' },
      { path: 'reference.period', label: 'period', unit: 's', kind: 'number', visible: (c) => c.reference.kind === 'levels' },
      { path: 'reference.omega', label: 'ω', unit: 'rad/s', kind: 'number', visible: (c) => c.reference.kind === 'sine' },
      { path: 'seed', label: 'seed', kind: 'integer' },
      { path: 't_end', label: 'T', unit: 's', kind: 'number' },
      { path: 'dt', label: 'dt', unit: 's', kind: 'number' },
    ],
  },
];
