package crappy.dynamics;

import static crappy.dynamics.SoftConstraints.ANCHOR;
import static crappy.dynamics.SoftConstraints.APPROACH;
import static crappy.dynamics.SoftConstraints.ARM_NA;
import static crappy.dynamics.SoftConstraints.ARM_NB;
import static crappy.dynamics.SoftConstraints.ARM_TA;
import static crappy.dynamics.SoftConstraints.ARM_TB;
import static crappy.dynamics.SoftConstraints.CURRENT_SEPARATION;
import static crappy.dynamics.SoftConstraints.HEADER;
import static crappy.dynamics.SoftConstraints.MAX_NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_IMPULSE;
import static crappy.dynamics.SoftConstraints.NORMAL_MASS;
import static crappy.dynamics.SoftConstraints.POINT;
import static crappy.dynamics.SoftConstraints.R_AX;
import static crappy.dynamics.SoftConstraints.R_AY;
import static crappy.dynamics.SoftConstraints.R_BX;
import static crappy.dynamics.SoftConstraints.R_BY;
import static crappy.dynamics.SoftConstraints.SEPARATION;
import static crappy.dynamics.SoftConstraints.TANGENT_IMPULSE;
import static crappy.dynamics.SoftConstraints.TANGENT_MASS;
import static crappy.dynamics.SoftConstraints.TURN_NA;
import static crappy.dynamics.SoftConstraints.TURN_NB;
import static crappy.dynamics.SoftConstraints.TURN_TA;
import static crappy.dynamics.SoftConstraints.TURN_TB;

/**
 * The soft step's prepare: each solvable contact's masses, arms, effective masses, approach
 * velocities and warm-started impulses computed from the narrow phase's contact and written
 * straight into its place in {@link SoftConstraints}, the only layout the soft step's sweeps read,
 * instead of into the {@link ContactSet} and copied from there. The arithmetic is
 * {@link ContactPreparation#prepare}'s, term for term, so every packed value has the bits the copy
 * had; the bodies' velocities are read from their solver slots, which hold them unchanged. Contacts are visited in contact order (ascending pair key), which is the order the
 * warm-start cache is matched in; the static-friction anchors go into the {@link ContactSet} as
 * before, for the warm-start store.
 */
final class SoftPreparation {
    private SoftPreparation() {
    }

    /**
     * Contact {@code k} of {@code set}, solvable and laid out as constraint {@code j} of {@code c}
     * ({@link SoftConstraints#layout}), its masses already in the set's header: its header values and points.
     */
    static void prepare(ContactSet set, int k, SoftConstraints c, int j, WarmStartCache cache, SolverBodies bodies) {
        double[] d = set.data;
        double[] out = c.data;
        double[] anchors = c.anchors;
        int base = k * ContactSet.STRIDE;
        int at = c.offset(j);
        double mA = d[base + ContactSet.INV_MASS_A];
        double mB = d[base + ContactSet.INV_MASS_B];
        double iA = d[base + ContactSet.INV_INERTIA_A];
        double iB = d[base + ContactSet.INV_INERTIA_B];
        double nx = d[base + ContactSet.NORMAL_X];
        double ny = d[base + ContactSet.NORMAL_Y];
        c.writeHeader(at, nx, ny, d[base + ContactSet.FRICTION], set.restitution[k], mA, mB, iA, iB);
        // tangent: the normal turned 90° clockwise
        double tx = ny;
        double ty = -nx;
        // only a bouncy contact's approach is ever read (the biased passes' tracking, restitution);
        // the slots hold the bodies' velocities as they are: nothing has changed them since
        boolean bouncy = set.restitution[k] != 0.0;
        double[] v = bodies.v;
        int sa = set.slotA[k] * SolverBodies.VELOCITY;
        int sb = set.slotB[k] * SolverBodies.VELOCITY;
        double vax = v[sa + SolverBodies.VX];
        double vay = v[sa + SolverBodies.VY];
        double wa = v[sa + SolverBodies.W];
        double vbx = v[sb + SolverBodies.VX];
        double vby = v[sb + SolverBodies.VY];
        double wb = v[sb + SolverBodies.W];
        int first = cache.findPair(set.pairKey[k]);
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = ContactSet.point(k, i);
            int q = k * ContactSet.MAX_POINTS + i;
            int o = at + HEADER + i * POINT;
            int r = (j * ContactSet.MAX_POINTS + i) * ANCHOR;
            double rAx = d[p + ContactSet.R_AX];
            double rAy = d[p + ContactSet.R_AY];
            double rBx = d[p + ContactSet.R_BX];
            double rBy = d[p + ContactSet.R_BY];
            double rnA = rAx * ny - rAy * nx;
            double rnB = rBx * ny - rBy * nx;
            out[o + NORMAL_MASS] = ContactPreparation.effectiveMass(mA, mB, iA, iB, rnA, rnB);
            double rtA = rAx * ty - rAy * tx;
            double rtB = rBx * ty - rBy * tx;
            out[o + TANGENT_MASS] = ContactPreparation.effectiveMass(mA, mB, iA, iB, rtA, rtB);
            out[o + ARM_TA] = rtA;
            out[o + ARM_TB] = rtB;
            out[o + ARM_NA] = rnA;
            out[o + ARM_NB] = rnB;
            out[o + TURN_TA] = iA * rtA;
            out[o + TURN_TB] = iB * rtB;
            out[o + TURN_NA] = iA * rnA;
            out[o + TURN_NB] = iB * rnB;
            if (bouncy) {
                // (vB + ωB×rB) − (vA + ωA×rA) along n: ContactPreparation.relativeVelocityX/Y's terms
                out[o + APPROACH] = ((vbx - wb * rBy) - (vax - wa * rAy)) * nx
                        + ((vby + wb * rBx) - (vay + wa * rAx)) * ny;
            }
            int entry = cache.findPoint(first, set.featureId[q]);
            // the narrow phase starts every point's impulses at zero
            out[o + NORMAL_IMPULSE] = entry >= 0 ? cache.normalImpulse(entry) : 0.0;
            out[o + TANGENT_IMPULSE] = entry >= 0 ? cache.tangentImpulse(entry) : 0.0;
            out[o + MAX_NORMAL_IMPULSE] = 0.0;
            double separation = d[p + ContactSet.SEPARATION];
            out[o + CURRENT_SEPARATION] = separation;
            anchors[r + SEPARATION] = separation;
            anchors[r + R_AX] = rAx;
            anchors[r + R_AY] = rAy;
            anchors[r + R_BX] = rBx;
            anchors[r + R_BY] = rBy;
            if (set.vertexPoint[q]) {
                ContactPreparation.anchor(set, k, i, entry, cache);
            }
        }
    }
}
