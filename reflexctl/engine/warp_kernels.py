"""The reflex law as Warp kernels, one thread per (world, muscle), on MuJoCo Warp's own arrays.

Why Warp kernels (and not a JAX or torch array module over Warp arrays): the physics state
(``mujoco_warp.Data``) already lives in Warp arrays on the device, and the law is a short
gather-and-sum per muscle over a fixed pathway list, which is one small kernel reading
``sensordata`` and writing ``ctrl`` in place. A kernel needs no second framework, no copy or
DLPack hand-over between frameworks each control step, and it can be recorded into the same
CUDA graph as ``mujoco_warp.step``, so a whole control step is one graph launch.

Everything is single precision, as MuJoCo Warp's ``Data`` is. Shapes: N = worlds (rows),
M = muscles, K = pathways (sorted by target: target i's pathways are ``starts[i]:starts[i+1]``).
"""

from __future__ import annotations

import warp as wp

wp.set_module_options({"enable_backward": False})


@wp.kernel
def delayed_signals(sensordata: wp.array2d(dtype=wp.float32), frc_adr: wp.array(dtype=wp.int32),
                    len_adr: wp.array(dtype=wp.int32), neg_inv_f0: wp.array(dtype=wp.float32),
                    inv_l0: wp.array(dtype=wp.float32), lr0: wp.array(dtype=wp.float32),
                    range0: wp.array(dtype=wp.float32), F: wp.array2d(dtype=wp.float32),
                    L: wp.array2d(dtype=wp.float32)):
    """F (N, M) = -delayed force / F0; L (N, M) = (delayed length - lr0) / L0 + range0
    (``controllers.sensors.SensorMap.signals``). Launch over (N, M)."""
    w, j = wp.tid()
    F[w, j] = sensordata[w, frc_adr[j]] * neg_inv_f0[j]
    L[w, j] = (sensordata[w, len_adr[j]] - lr0[j]) * inv_l0[j] + range0[j]


@wp.kernel
def reflex_excitation(F: wp.array2d(dtype=wp.float32), L: wp.array2d(dtype=wp.float32),
                      c0: wp.array2d(dtype=wp.float32), kf: wp.array2d(dtype=wp.float32),
                      kl: wp.array2d(dtype=wp.float32), l0ref: wp.array2d(dtype=wp.float32),
                      source: wp.array(dtype=wp.int32), starts: wp.array(dtype=wp.int32),
                      length_offset: wp.int32, rectified: wp.int32, alive: wp.array(dtype=wp.int32),
                      ctrl: wp.array2d(dtype=wp.float32)):
    """ctrl (N, M) = clip(C0 + sum_k KF_k F[source_k] + KL_k (L[source_k] - l0ref_k), 0, 1) for a
    live world, 0 for a fallen one (``controllers.reflex.reflex_sum``). Without a length offset
    (length_offset 0) l0ref is not read (any shape); rectified clamps the offset length at 0.
    Launch over (N, M)."""
    w, i = wp.tid()
    if alive[w] == 0:
        ctrl[w, i] = 0.0
        return
    u = c0[w, i]
    for k in range(starts[i], starts[i + 1]):
        s = source[k]
        dl = L[w, s]
        if length_offset != 0:
            dl = dl - l0ref[w, k]
            if rectified != 0:
                dl = wp.max(dl, 0.0)
        u = u + kf[w, k] * F[w, s] + kl[w, k] * dl
    ctrl[w, i] = wp.clamp(u, 0.0, 1.0)


@wp.kernel
def park_fallen(alive: wp.array(dtype=wp.int32), qpos0: wp.array2d(dtype=wp.float32),
                qpos: wp.array2d(dtype=wp.float32), qvel: wp.array2d(dtype=wp.float32)):
    """A fallen world back at its start pose, at rest (qpos (N, nq) = qpos0, qvel (N, nv) = 0), so
    that it cannot blow up or pile up contacts while the others go on. Launch over (N,)."""
    w = wp.tid()
    if alive[w] != 0:
        return
    for j in range(qpos.shape[1]):
        qpos[w, j] = qpos0[w, j]
    for j in range(qvel.shape[1]):
        qvel[w, j] = 0.0


@wp.kernel
def gather_sample(qpos: wp.array2d(dtype=wp.float32), qvel: wp.array2d(dtype=wp.float32),
                  act: wp.array2d(dtype=wp.float32), ctrl: wp.array2d(dtype=wp.float32),
                  sensordata: wp.array2d(dtype=wp.float32), actuator_length: wp.array2d(dtype=wp.float32),
                  actuator_velocity: wp.array2d(dtype=wp.float32), actuator_force: wp.array2d(dtype=wp.float32),
                  subtree_com: wp.array2d(dtype=wp.vec3), xpos: wp.array2d(dtype=wp.vec3),
                  geom_xpos: wp.array2d(dtype=wp.vec3), grf_z_adr: wp.array(dtype=wp.int32),
                  hoof_body: wp.array(dtype=wp.int32), hoof_sphere: wp.array(dtype=wp.int32),
                  out: wp.array2d(dtype=wp.float32)):
    """One world's measure sample as one row of out (N, S), in the column order of
    ``warp_backend.SampleLayout``: qpos, qvel, act, ctrl, vertical GRF per limb, actuator length,
    velocity and force, COM (3), hoof body positions (4 x 3), hoof sphere heights. Launch over (N,)."""
    w = wp.tid()
    c = int(0)
    for j in range(qpos.shape[1]):
        out[w, c] = qpos[w, j]
        c += 1
    for j in range(qvel.shape[1]):
        out[w, c] = qvel[w, j]
        c += 1
    for j in range(act.shape[1]):
        out[w, c] = act[w, j]
        c += 1
    for j in range(ctrl.shape[1]):
        out[w, c] = ctrl[w, j]
        c += 1
    for j in range(grf_z_adr.shape[0]):
        out[w, c] = sensordata[w, grf_z_adr[j]]
        c += 1
    for j in range(actuator_length.shape[1]):
        out[w, c] = actuator_length[w, j]
        c += 1
    for j in range(actuator_velocity.shape[1]):
        out[w, c] = actuator_velocity[w, j]
        c += 1
    for j in range(actuator_force.shape[1]):
        out[w, c] = actuator_force[w, j]
        c += 1
    com = subtree_com[w, 0]
    for k in range(3):
        out[w, c] = com[k]
        c += 1
    for j in range(hoof_body.shape[0]):
        p = xpos[w, hoof_body[j]]
        for k in range(3):
            out[w, c] = p[k]
            c += 1
    for j in range(hoof_sphere.shape[0]):
        out[w, c] = geom_xpos[w, hoof_sphere[j]][2]
        c += 1
