// The ABS lab's parameter panel: every field with its unit.

const kind = (...kinds) => (c) => kinds.includes(c.controller.kind)
  || (c.controller.kind === 'surface_id' && kinds.includes(c.controller.id_inner));
const SURFACES = [
  ['asphalt_dry', 'asphalt, dry'], ['asphalt_wet', 'asphalt, wet'], ['concrete_dry', 'concrete, dry'],
  ['cobblestone_dry', 'cobblestone, dry'], ['cobblestone_wet', 'cobblestone, wet'], ['snow', 'snow'],
  ['ice', 'ice'], ['table', 'own table (JSON)'],
];
export { SURFACES };

export const CONTROLLERS = [
  ['none', 'no ABS'],
  ['bang_bang', 'bang-bang'],
  ['rule_based', 'rule-based (Fig. 4)'],
  ['fuzzy', 'fuzzy [25]'],
  ['sliding_mode', 'sliding mode [24]'],
  ['optimum_search', 'optimum search [3]'],
  ['surface_id', 'surface identification'],
];

export const ABS_FIELDS = [
  {
    title: 'Stop',
    fields: [
      { path: 'v0_kmh', label: 'v<sub>0</sub>', unit: 'km/h', kind: 'number' },
      { path: 'road.0.surface', label: 'surface', kind: 'select', options: SURFACES },
      {
        path: 'vehicle.form', label: 'vehicle', kind: 'select',
        options: [['quarter_car', 'quarter car'], ['two_axle', 'two-axle'], ['mathworks', 'MathWorks wheel']],
      },
      { path: 'driver.pressure', label: 'pedal', unit: 'bar', kind: 'number', title: 'the driver’s pressure demand' },
      { path: 'driver.ramp_time', label: 'ramp', unit: 's', kind: 'number', title: '0 for a step' },
    ],
  },
  {
    title: 'Brake hydraulics',
    fields: [
      { path: 'brake.delay', label: 'T<sub>d</sub>', unit: 's', kind: 'number', title: 'transport delay' },
      { path: 'brake.lag', label: 'τ', unit: 's', kind: 'number', title: 'first-order lag' },
      { path: 'brake.p_max', label: 'P<sub>max</sub>', unit: 'bar', kind: 'number' },
      { path: 'brake.apply_rate', label: 'apply', unit: 'bar/s', kind: 'number', visible: kind('bang_bang', 'rule_based') },
      { path: 'brake.release_rate', label: 'release', unit: 'bar/s', kind: 'number', visible: kind('bang_bang', 'rule_based') },
    ],
  },
  {
    title: 'Controller (charted lane)',
    fields: [
      { path: 'controller.kind', label: 'law', kind: 'select', options: CONTROLLERS },
      {
        path: 'controller.id_inner', label: 'inner', kind: 'select', visible: (c) => c.controller.kind === 'surface_id',
        options: [['sliding_mode', 'sliding mode'], ['fuzzy', 'fuzzy']],
      },
      { path: 'controller.target_slip', label: 'λ*', kind: 'number', visible: kind('bang_bang', 'fuzzy', 'sliding_mode', 'surface_id', 'optimum_search'), title: 'target slip (the start for search and identification)' },
      { path: 'controller.smc_gain', label: 'k', unit: '1/s', kind: 'number', visible: kind('sliding_mode', 'optimum_search') },
      { path: 'controller.smc_boundary', label: 'φ', kind: 'number', visible: kind('sliding_mode', 'optimum_search'), title: 'boundary layer' },
      { path: 'controller.fuzzy_error_scale', label: 'e scale', kind: 'number', visible: kind('fuzzy') },
      { path: 'controller.fuzzy_rate_scale', label: 'ė scale', unit: '1/s', kind: 'number', visible: kind('fuzzy') },
      { path: 'controller.fuzzy_rate_max', label: 'Ṗ max', unit: 'bar/s', kind: 'number', visible: kind('fuzzy') },
      { path: 'controller.decel_threshold', label: '−ω̇R >', unit: 'm/s²', kind: 'number', visible: kind('rule_based') },
      { path: 'controller.accel_threshold', label: 'ω̇R >', unit: 'm/s²', kind: 'number', visible: kind('rule_based') },
      { path: 'controller.slip_threshold', label: 'λ >', kind: 'number', visible: kind('rule_based') },
      { path: 'controller.search_ramp', label: 'ρ', unit: '1/s', kind: 'number', visible: kind('optimum_search') },
      { path: 'controller.search_alpha', label: 'α', kind: 'number', visible: kind('optimum_search') },
      { path: 'controller.search_slip_rate', label: 'K', unit: '1/s', kind: 'number', visible: kind('optimum_search') },
      { path: 'controller.id_forgetting', label: 'forget', unit: 's', kind: 'number', visible: (c) => c.controller.kind === 'surface_id' },
    ],
  },
  {
    title: 'Run',
    fields: [
      { path: 'cut_out_speed', label: 'cut-out', unit: 'm/s', kind: 'number' },
      { path: 'vehicle.relaxation_length', label: 'relax. len.', unit: 'm', kind: 'number', title: 'tire relaxation length: first-order slip dynamics; 0 for none' },
      { path: 'controller_period', label: 'T<sub>s</sub>', unit: 's', kind: 'number' },
      { path: 'dt', label: 'dt', unit: 's', kind: 'number' },
    ],
  },
];
