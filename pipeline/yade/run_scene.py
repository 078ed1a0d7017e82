# The scene run by YADE (https://yade-dem.org, Debian package `yade`), its
# output written in swellcheck's DEM contract (docs/dem-contract.md), so that
# `swellcheck compare` and `swellcheck report` judge it as they judge
# swellcheck's own DEM.
#
# Run:  yade -n -x -j1 THIS_SCRIPT [--out DIR/SCENE/dem] [--yield zeta|native]
# (without --out: the dem/ folder beside this script's folder). Nothing is
# written there unless the run ends well: the files are staged in a
# temporary folder and renamed at the end.
#
# The model, and where YADE's differs from swellcheck's (the report repeats
# this):
# - Disks: YADE's spheres in the plane z = 0 with the z translation and the
#   x and y rotations blocked (blockedDOFs 'zXY'); mass and moment of
#   inertia are set to the disks' (rho pi D^2/4 and m D^2/8), not the
#   spheres'. The mass does not follow the swelling, as in swellcheck's
#   default.
# - Bonds: the sample's bonded pairs, made with createInteraction, with
#   kn = E_n, ks = E_t, kr = E_gamma (CohFrictPhys) and the rest state set
#   force-free (unp = the overlap at t = 0). YADE's law
#   (Law2_ScGeom6D_CohFrictPhys_CohesionMoment, incremental form) is the
#   same linear law to first order in the displacements: its shear and
#   rolling springs are incremental, swellcheck's follow two body-fixed edge
#   points exactly, and swellcheck's tangential force carries the geometric
#   term of a turning normal (second order).
# - Yield: with --yield zeta (the default) a hook applies swellcheck's yield
#   surface zeta = -f_n/f_n^y + (f_t/f_t^y)^2 + (M/M^y)^2 - 1 >= 0 to YADE's
#   forces after each force evaluation, and YADE's own limits are set out of
#   reach. With --yield native YADE breaks a bond by its own criteria: in
#   tension at -f_n > f_n^y (normalAdhesion) and in shear at
#   |f_t| > f_t^y + f_n tan(phi) (shearAdhesion, Mohr-Coulomb); it has no
#   combined criterion and no moment criterion.
# - Broken bonds and new contacts: YADE's frictional contact (linear normal
#   repulsion while the disks overlap, Coulomb friction mu), with kn = E_n
#   and ks = E_t set by the hook; no rolling resistance (alphaKr = 0), as in
#   swellcheck.
# - Damping: YADE has no viscous contact damping for this law. The hook adds
#   swellcheck's: forces -c (relative velocity of the contact's edge points,
#   including the swelling of the radii) in the normal and tangential
#   directions and a torque -c_r (relative spin) on bonds, the normal part
#   on frictional contacts, with c = 2 z sqrt(k m_eff) for each mode as in
#   dem/contact_damping.h. YADE's velocities are those of its leapfrog
#   (half a step behind the positions); NewtonIntegrator's own (Cundall)
#   damping is off.
# - Swelling: every radius is set after each step, D <- D exp(s dt), with
#   s = alpha r/R0 (gradient), alpha (uniform) or alpha for one disk.
# - Time step, end condition and snapshot times are the scene's; the time
#   step is swellcheck's for the sample (O.dt, fixed).
import json
import math
import os
import shutil
import sys
import time

DATA = json.loads(r'''@DATA@''')


def parse_arguments(argv):
    here = os.path.dirname(os.path.abspath(argv[0]))
    out = os.path.join(os.path.dirname(here), 'dem')
    yield_rule = 'zeta'
    k = 1
    while k < len(argv):
        if argv[k] == '--out' and k + 1 < len(argv):
            out = argv[k + 1]
            k += 2
        elif argv[k] == '--yield' and k + 1 < len(argv) and argv[k + 1] in ('zeta', 'native'):
            yield_rule = argv[k + 1]
            k += 2
        else:
            sys.stderr.write('run_scene.py: unknown argument %r (expected --out DIR, --yield zeta|native)\n'
                             % argv[k])
            sys.exit(2)
    return os.path.abspath(out), yield_rule


OUT, YIELD_RULE = parse_arguments(sys.argv)
# OUT is replaced at the end: only an empty folder or a YADE run's dem/.
if os.path.exists(OUT):
    previous = os.path.join(OUT, 'run.json')
    replaceable = os.path.isdir(OUT) and (not os.listdir(OUT) or (
        os.path.isfile(previous) and json.load(open(previous)).get('engine') == 'yade'))
    if not replaceable:
        sys.stderr.write('run_scene.py: --out %s: exists and is not a YADE run\'s dem/ folder (its run.json '
                         'says engine yade): refusing to replace it\n' % OUT)
        sys.exit(2)
P = DATA['parameters']
E_N, E_T, E_G = P['normal_stiffness'], P['tangential_stiffness'], P['rotational_stiffness']
F_NY, F_TY, M_Y = P['normal_yield_force'], P['tangential_yield_force'], P['yield_moment']
Z = P['damping_ratio']
MU = P['friction']
RHO = P['density']
ALPHA = P['swelling_rate']
FIELD = P['swelling_field']
CX, CY = P['centre']
R0 = P['R0']
DT = P['time_step']
END_TIME = P['end_time']
END_CONDITION = P['end_condition']
SERIES_INTERVAL = max(1, int(P['series_interval']))
SNAPSHOT_TIMES = sorted(P['snapshot_times'])
SWELLING_ID = P['swelling_particle']
OUT_OF_REACH = 1e300

O.reset()
material = O.materials.append(CohFrictMat(
    young=1.0, poisson=1.0, density=RHO, frictionAngle=math.atan(MU), isCohesive=False,
    momentRotationLaw=True, alphaKr=0.0, alphaKtw=0.0, etaRoll=-1.0, etaTwist=-1.0,
    normalCohesion=-1, shearCohesion=-1, fragile=True))

ids = []          # sample ids, by YADE body id
body_of = {}      # YADE body id by sample id
for pid, x, y, diameter in DATA['particles']:
    body = utils.sphere((x, y, 0.0), 0.5 * diameter, material=material)
    body.state.blockedDOFs = 'zXY'
    mass = RHO * math.pi * diameter * diameter / 4.0
    inertia = mass * diameter * diameter / 8.0
    body.state.mass = mass
    body.state.inertia = (inertia, inertia, inertia)
    body_of[pid] = O.bodies.append(body)
    ids.append(pid)
bodies = list(O.bodies)
states = [b.state for b in bodies]
shapes = [b.shape for b in bodies]
masses = [s.mass for s in states]
inertias = [s.inertia[2] for s in states]
N = len(bodies)

collider = InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0.0)
newton = NewtonIntegrator(damping=0.0, gravity=(0, 0, 0))
O.engines = [
    ForceResetter(),
    collider,
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False, setCohesionOnNewContacts=False)],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True, always_use_moment_law=False)]),
    # initRun: from the first step on (a PyRunner skips step 0 by default,
    # which had left the radii one step of swelling behind).
    PyRunner(command='contact_hook()', iterPeriod=1, initRun=True, label='contacts'),
    newton,
    PyRunner(command='after_step()', iterPeriod=1, initRun=True, label='after'),
]
O.dt = DT


def critical_coefficient(stiffness, effective_mass):
    return 2.0 * Z * math.sqrt(stiffness * effective_mass)


# Bonds: (i, j) YADE ids -> [interaction, c_n, c_t, c_r]
bonds = {}
for a, b in DATA['bonds']:
    i, j = body_of[a], body_of[b]
    interaction = utils.createInteraction(i, j)
    phys = interaction.phys
    phys.kn, phys.ks, phys.kr, phys.ktw = E_N, E_T, E_G, 0.0
    phys.cohesionBroken = False
    phys.momentRotationLaw = True
    phys.fragile = True
    # Native yield: YADE's shear limit f_t^y + f_n tan(phi) (Mohr-Coulomb).
    phys.cohesionDisablesFriction = False
    if YIELD_RULE == 'native':
        phys.normalAdhesion, phys.shearAdhesion = F_NY, F_TY
    else:
        phys.normalAdhesion, phys.shearAdhesion = OUT_OF_REACH, OUT_OF_REACH
    phys.unp = interaction.geom.penetrationDepth
    ri, rj = shapes[i].radius, shapes[j].radius
    mi, mj, ii, ij = masses[i], masses[j], inertias[i], inertias[j]
    c_n = critical_coefficient(E_N, mi * mj / (mi + mj))
    c_t = critical_coefficient(E_T, 1.0 / (1.0 / mi + 1.0 / mj + ri * ri / ii + rj * rj / ij))
    c_r = critical_coefficient(E_G, ii * ij / (ii + ij))
    bonds[(interaction.id1, interaction.id2)] = [interaction, c_n, c_t, c_r]
INITIAL_BONDS = len(bonds)

# Swelling rates (per unit time) of each body.
rates = [0.0] * N
swelling_body = body_of[SWELLING_ID] if SWELLING_ID >= 0 else -1


def update_rates():
    if FIELD == 'gradient':
        for k in range(N):
            p = states[k].pos
            rates[k] = ALPHA * math.hypot(p[0] - CX, p[1] - CY) / R0
    elif FIELD == 'uniform':
        for k in range(N):
            rates[k] = ALPHA
    else:
        rates[swelling_body] = ALPHA


# The outer ring (R) and the crack tracker, as in dem/simulation.cc and
# dem/crack_tracker.cc.
d_max = max(2.0 * s.radius for s in shapes)
outer_ring = []
on_edge = [False] * N
ring_initial_sum = 0.0
for k in range(N):
    p = states[k].pos
    edge = math.hypot(p[0] - CX, p[1] - CY) + shapes[k].radius
    if edge >= R0 - d_max:
        outer_ring.append(k)
        ring_initial_sum += edge
        on_edge[k] = True
CRACK_INNER = max(P['crack_through_centre_radius'], d_max / R0)
parent = list(range(N))
reaches_centre = [False] * N
reaches_edge = [False] * N
crack_through = False


def find(k):
    while parent[k] != k:
        parent[k] = parent[parent[k]]
        k = parent[k]
    return k


def book_crack(i, j, r_over_r):
    global crack_through
    a, b = find(i), find(j)
    if a != b:
        parent[b] = a
        reaches_centre[a] = reaches_centre[a] or reaches_centre[b]
        reaches_edge[a] = reaches_edge[a] or reaches_edge[b]
    if r_over_r <= CRACK_INNER:
        reaches_centre[a] = True
    if on_edge[i] or on_edge[j]:
        reaches_edge[a] = True
    if reaches_centre[a] and reaches_edge[a]:
        crack_through = True


def current_radius():
    total = 0.0
    for k in outer_ring:
        p = states[k].pos
        total += math.hypot(p[0] - CX, p[1] - CY) + shapes[k].radius
    return R0 * total / ring_initial_sum


def yield_terms(f_n, f_t, moment):
    return (-f_n / F_NY, (f_t / F_TY) ** 2, (moment / M_Y) ** 2)


# What the hook measured in this step's force evaluation.
last = {'max_tensile': 0.0, 'sum_tensile': 0.0, 'tensile': 0, 'max_zeta': -1.0, 'frictional': 0}
breaks = []            # rows of breaks.csv
last_actions = {}      # native yield: each bond's actions at the last evaluation
next_snapshot = 0
series = []
snapshot_rows = []
stop_reason = None
final_state = None     # (t, step) of the state the run stopped at
wall_start = time.time()
DOMINANT = ('normal', 'tangential', 'rotational')


def contact_pass(apply, record, skip=()):
    """One pass over the interactions at this step's state (positions x_n,
    radii D_n, YADE's forces at x_n). With apply: the damping forces, the
    yield (bonds the hook breaks are undone and returned), the stiffness of
    new contacts and the measures. With record: the contact rows of a
    snapshot (intact bonds and touching contacts, as swellcheck's)."""
    contacts = [] if record else None
    broken = []   # (i, j, x, y, f_n, f_t, M, zeta, dominant)
    max_tensile, sum_tensile, tensile, max_zeta, frictional = 0.0, 0.0, 0, -1.0, 0
    seen = 0
    forces = O.forces
    for interaction in O.interactions:
        if not interaction.isReal:
            continue
        i, j = interaction.id1, interaction.id2
        if (i, j) in skip:
            continue
        bond = bonds.get((i, j))
        phys, geom = interaction.phys, interaction.geom
        if bond is not None and phys.cohesionBroken:
            bond = None   # broken by YADE (native yield); booked below
        n = geom.normal
        nx, ny = n[0], n[1]
        tx, ty = -ny, nx
        fn_vec, fs_vec = phys.normalForce, phys.shearForce
        f_n = fn_vec[0] * nx + fn_vec[1] * ny
        f_t = fs_vec[0] * tx + fs_vec[1] * ty
        si, sj = states[i], states[j]
        ri, rj = shapes[i].radius, shapes[j].radius
        vi, vj = si.vel, sj.vel
        wi, wj = si.angVel[2], sj.angVel[2]
        # Relative velocity of the edge points (j's minus i's): centres,
        # spins about the contact arms (r_i n, -r_j n), swelling radii.
        dvx = vj[0] - vi[0] - wj * (-rj * ny) + wi * (ri * ny)
        dvy = vj[1] - vi[1] + wj * (-rj * nx) - wi * (ri * nx)
        normal_rate = dvx * nx + dvy * ny - (rates[i] * ri + rates[j] * rj)
        if bond is None:
            c_n = critical_coefficient(E_N, masses[i] * masses[j] / (masses[i] + masses[j]))
            damp_x, damp_y = -c_n * normal_rate * nx, -c_n * normal_rate * ny
            if apply:
                frictional += 1
                if phys.kn != E_N:
                    # A new contact: YADE's functor gave it its own stiffness
                    # for this step's force; brought to E_n (a normal force:
                    # no torque about the centres), E_n and E_t from now on.
                    extra = E_N / phys.kn - 1.0
                    forces.addF(j, (extra * fn_vec[0], extra * fn_vec[1], 0.0))
                    forces.addF(i, (-extra * fn_vec[0], -extra * fn_vec[1], 0.0))
                    fn_vec = (fn_vec[0] * (1.0 + extra), fn_vec[1] * (1.0 + extra), 0.0)
                    f_n *= 1.0 + extra
                    phys.kn, phys.ks = E_N, E_T
                forces.addF(j, (damp_x, damp_y, 0.0))
                forces.addF(i, (-damp_x, -damp_y, 0.0))
            if record:
                cp = geom.contactPoint
                contacts.append((ids[i], ids[j], 0, f_n - c_n * normal_rate, f_t, 0.0, float('nan'),
                                 fn_vec[0] + fs_vec[0] + damp_x, fn_vec[1] + fs_vec[1] + damp_y,
                                 cp[0], cp[1], sj.pos[0] - si.pos[0], sj.pos[1] - si.pos[1]))
            continue
        seen += 1
        _, c_n, c_t, c_r = bond
        # YADE's bending moment is the torque on j, -kr (theta_j - theta_i):
        # swellcheck's M = E_gamma gamma is its opposite.
        moment = -phys.moment_bending[2]
        terms = yield_terms(f_n, f_t, moment)
        zeta = terms[0] + terms[1] + terms[2] - 1.0
        if apply and YIELD_RULE == 'zeta' and zeta >= 0.0:
            cp = geom.contactPoint
            broken.append((i, j, cp[0], cp[1], f_n, f_t, moment, zeta, DOMINANT[terms.index(max(terms))]))
            phys.cohesionBroken = True
            phys.normalAdhesion, phys.shearAdhesion = 0.0, 0.0
            # A frictional contact from now on: repulsion by the overlap
            # alone, as swellcheck's, and no moment.
            phys.unp = 0.0
            phys.moment_bending = Vector3(0, 0, 0)
            del bonds[(i, j)]
            # A bond breaks before it acts in the step that breaks it, as in
            # swellcheck: undo what the law applied (the force at the
            # contact point on j, its opposite on i, and the moment).
            fx, fy = fn_vec[0] + fs_vec[0], fn_vec[1] + fs_vec[1]
            ax_i, ay_i = cp[0] - si.pos[0], cp[1] - si.pos[1]
            ax_j, ay_j = cp[0] - sj.pos[0], cp[1] - sj.pos[1]
            forces.addF(i, (fx, fy, 0.0))
            forces.addF(j, (-fx, -fy, 0.0))
            forces.addT(i, (0.0, 0.0, ax_i * fy - ay_i * fx - moment))
            forces.addT(j, (0.0, 0.0, -(ax_j * fy - ay_j * fx) + moment))
            continue
        tangential_rate = dvx * tx + dvy * ty
        damp_x = -c_n * normal_rate * nx - c_t * tangential_rate * tx
        damp_y = -c_n * normal_rate * ny - c_t * tangential_rate * ty
        if apply:
            if YIELD_RULE == 'native':
                cp = geom.contactPoint
                last_actions[(i, j)] = (cp[0], cp[1], f_n, f_t, moment, zeta, terms)
            max_zeta = max(max_zeta, zeta)
            if f_n < 0.0:
                tensile += 1
                sum_tensile -= f_n
                max_tensile = max(max_tensile, -f_n)
            # Applied at the contact point: torques r_j (-n) x F on j, r_i n x (-F) on i.
            spin_torque = -c_r * (wj - wi)
            forces.addF(j, (damp_x, damp_y, 0.0))
            forces.addF(i, (-damp_x, -damp_y, 0.0))
            forces.addT(j, (0.0, 0.0, -rj * (nx * damp_y - ny * damp_x) + spin_torque))
            forces.addT(i, (0.0, 0.0, -ri * (nx * damp_y - ny * damp_x) - spin_torque))
        if record:
            cp = geom.contactPoint
            contacts.append((ids[i], ids[j], 1, f_n - c_n * normal_rate, f_t, moment, zeta,
                             fn_vec[0] + fs_vec[0] + damp_x, fn_vec[1] + fs_vec[1] + damp_y,
                             cp[0], cp[1], sj.pos[0] - si.pos[0], sj.pos[1] - si.pos[1]))
    if apply and seen < len(bonds):
        # Bonds YADE broke (native yield) or deleted: their last actions.
        for key in [k for k, bond in bonds.items()
                    if not bond[0].isReal or bond[0].phys.cohesionBroken]:
            x, y, f_n, f_t, moment, zeta, terms = last_actions.get(key, (float('nan'),) * 6 + ((0, 0, 0),))
            broken.append((key[0], key[1], x, y, f_n, f_t, moment, zeta, DOMINANT[terms.index(max(terms))]))
            del bonds[key]
    if apply:
        last.update(max_tensile=max_tensile, sum_tensile=sum_tensile, tensile=tensile,
                    max_zeta=max_zeta, frictional=frictional)
    return contacts, broken


staging = OUT + '.yade-%d.tmp' % os.getpid()
if os.path.exists(staging):
    shutil.rmtree(staging)
os.makedirs(os.path.join(staging, 'snapshots'))


def fmt(value):
    if isinstance(value, float):
        if math.isnan(value):
            return 'nan'
        if math.isinf(value):
            return 'inf' if value > 0 else '-inf'
        return '%.17g' % value
    return str(value)


def write_csv(path, header, rows):
    with open(os.path.join(staging, path), 'w') as out:
        out.write(','.join(header) + '\n')
        for row in rows:
            out.write(','.join(fmt(v) for v in row) + '\n')


def record_series(radius, now, step):
    tensile = last['tensile']
    series.append((now, step, radius, len(bonds), INITIAL_BONDS - len(bonds), last['frictional'],
                   last['max_zeta'], last['max_tensile'],
                   last['sum_tensile'] / tensile if tensile else 0.0))


def write_snapshot(radius, now, step, contacts):
    index = len(snapshot_rows)
    particles_file = 'snapshots/snapshot-%04d-particles.csv' % index
    contacts_file = 'snapshots/snapshot-%04d-contacts.csv' % index
    rows = []
    for k in range(N):
        s = states[k]
        rows.append((ids[k], s.pos[0], s.pos[1], 2.0 * shapes[k].radius, s.vel[0], s.vel[1], s.angVel[2],
                     s.rot()[2]))
    write_csv(particles_file, ('id', 'x', 'y', 'D', 'vx', 'vy', 'omega', 'rotation'), rows)
    # Intact bonds first, then frictional contacts (as swellcheck's).
    write_csv(contacts_file, ('i', 'j', 'bonded', 'normal_force', 'tangential_force', 'moment', 'zeta',
                              'force_x', 'force_y', 'contact_x', 'contact_y', 'branch_x', 'branch_y'),
              sorted(contacts, key=lambda c: -c[2]))
    snapshot_rows.append((index, now, step, radius, particles_file, contacts_file))


def contact_hook():
    """After YADE's force evaluation, at the state of step n (t = O.time):
    damping, yield, breaks, the series, the snapshots and the end, all of
    that one state, as swellcheck records the end of each step."""
    global next_snapshot, stop_reason, final_state
    now, step = O.time, O.iter
    due = next_snapshot < len(SNAPSHOT_TIMES) and SNAPSHOT_TIMES[next_snapshot] <= now + 1e-9 * DT
    out_of_time = now >= END_TIME - 1e-9 * DT
    contacts, broken = contact_pass(apply=True, record=due or out_of_time)
    radius = current_radius() if (broken or due or out_of_time or step % SERIES_INTERVAL == 0) else None
    for i, j, x, y, f_n, f_t, moment, zeta, dominant in broken:
        r_over_r = math.hypot(x - CX, y - CY) / radius
        breaks.append((now, step, ids[i], ids[j], x, y, r_over_r, f_n, f_t, moment, zeta, dominant))
        book_crack(i, j, r_over_r)
    if out_of_time:
        stop_reason = 'end time'
    elif END_CONDITION == 'first break' and breaks:
        stop_reason = 'first break'
    elif END_CONDITION == 'crack through' and crack_through:
        stop_reason = 'crack through'
    if stop_reason is not None and contacts is None:
        # The final state's contacts, without the bonds that broke in it.
        contacts, _ = contact_pass(apply=False, record=True,
                                   skip=set((i, j) for i, j, *rest in broken))
        radius = radius if radius is not None else current_radius()
    if step % SERIES_INTERVAL == 0 or stop_reason is not None:
        record_series(radius, now, step)
    while next_snapshot < len(SNAPSHOT_TIMES) and SNAPSHOT_TIMES[next_snapshot] <= now + 1e-9 * DT:
        write_snapshot(radius, now, step, contacts)
        next_snapshot += 1
    if stop_reason is not None:
        if not snapshot_rows or snapshot_rows[-1][2] != step:
            write_snapshot(radius, now, step, contacts)
        final_state = (now, step)
        O.pause()   # this step's integration still runs; its state is not recorded


def after_step():
    """After the positions moved: the radii swell over the step."""
    if ALPHA != 0.0 and final_state is None:
        update_rates()
        for k in range(N):
            if rates[k] != 0.0:
                shapes[k].radius *= math.exp(rates[k] * DT)


try:
    update_rates()
    O.run(int(math.ceil(END_TIME / DT)) + 2, True)
    if final_state is None:
        raise RuntimeError('the run ended at step %d without reaching its end condition' % O.iter)
    wall = time.time() - wall_start

    write_csv('series.csv', ('t', 'step', 'R', 'intact_bonds', 'broken_bonds', 'frictional_contacts', 'max_zeta',
                             'max_tensile_force', 'mean_tensile_force'), series)
    write_csv('breaks.csv', ('t', 'step', 'i', 'j', 'x', 'y', 'r_over_R', 'normal_force', 'tangential_force',
                             'moment', 'zeta', 'dominant'), breaks)
    write_csv('snapshots.csv', ('index', 't', 'step', 'R', 'particles', 'contacts'), snapshot_rows)
    import yade.config
    run = {
        'engine': 'yade',
        'engine_version': 'Yade ' + str(getattr(yade.config, 'version', 'unknown')),
        'dem_contract': 1,
        'stop_reason': stop_reason,
        'end_time': final_state[0],
        'time_step': O.dt,
        'steps': final_state[1],
        'breaks': len(breaks),
        'snapshots': len(snapshot_rows),
        'wall_s': wall,
        'threads': 1,
        'particle_steps_per_second': final_state[1] * N / wall if wall > 0 else 0.0,
        'yield_rule': YIELD_RULE,
        'scene': DATA['scene'],
        'sample_hash': DATA['sample_hash'],
        'exported_by': DATA['exported_by'],
    }
    if SWELLING_ID >= 0:
        run['swelling_particle'] = SWELLING_ID
    with open(os.path.join(staging, 'run.json'), 'w') as out:
        json.dump(run, out, indent=2)
        out.write('\n')
    if os.path.exists(OUT):
        shutil.rmtree(OUT)
    os.rename(staging, OUT)
except BaseException:
    shutil.rmtree(staging, ignore_errors=True)
    raise
print('run_scene.py: %s: %d steps to t = %g (%s), %d breaks, %.1f s; written to %s'
      % (DATA['scene'], final_state[1], final_state[0], stop_reason, len(breaks), wall, OUT))
sys.exit(0)
