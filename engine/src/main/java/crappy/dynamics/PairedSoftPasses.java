package crappy.dynamics;

import static crappy.dynamics.SoftConstraints.ARM_NA;
import static crappy.dynamics.SoftConstraints.ARM_NB;
import static crappy.dynamics.SoftConstraints.ARM_TA;
import static crappy.dynamics.SoftConstraints.ARM_TB;
import static crappy.dynamics.SoftConstraints.BOUNCY;
import static crappy.dynamics.SoftConstraints.CURRENT_SEPARATION;
import static crappy.dynamics.SoftConstraints.FLAGS;
import static crappy.dynamics.SoftConstraints.FRICTION;
import static crappy.dynamics.SoftConstraints.HEADER;
import static crappy.dynamics.SoftConstraints.INFO_STRIDE;
import static crappy.dynamics.SoftConstraints.NORMAL_X;
import static crappy.dynamics.SoftConstraints.NORMAL_Y;
import static crappy.dynamics.SoftConstraints.OFFSET;
import static crappy.dynamics.SoftConstraints.POINT;
import static crappy.dynamics.SoftConstraints.POINT_COUNT_MASK;
import static crappy.dynamics.SoftConstraints.PUSH_AX;
import static crappy.dynamics.SoftConstraints.PUSH_AY;
import static crappy.dynamics.SoftConstraints.PUSH_BX;
import static crappy.dynamics.SoftConstraints.PUSH_BY;
import static crappy.dynamics.SoftConstraints.SLOT_A;
import static crappy.dynamics.SoftConstraints.SLOT_B;
import static crappy.dynamics.SoftConstraints.TURN_NA;
import static crappy.dynamics.SoftConstraints.TURN_NB;
import static crappy.dynamics.SoftConstraints.TURN_TA;
import static crappy.dynamics.SoftConstraints.TURN_TB;
import static crappy.dynamics.SolverBodies.VELOCITY;
import static crappy.dynamics.SolverBodies.VX;
import static crappy.dynamics.SolverBodies.VY;
import static crappy.dynamics.SolverBodies.W;

/**
 * One velocity pass over two neighbouring constraints marked {@link SoftConstraints#PAIRED}: the
 * same point count, no slot either writes shared ({@link SoftSchedule}). The code is
 * {@link SoftStepPasses}'s single-constraint pass written out for both, step for step: the first
 * points' normal impulses of both, then the second points', then friction likewise. Each
 * constraint's arithmetic is exactly its own pass's, in its order, and the two read and write
 * disjoint velocities, so the result is bit for bit that of solving one after the other; what
 * changes is that the processor has two independent dependency chains to overlap, where a single
 * constraint's points each wait on the velocities the previous point changed.
 */
final class PairedSoftPasses {
    private PairedSoftPasses() {
    }

    /** Constraints {@code j} and {@code j + 1} of {@code c}, one pass (see {@link SoftStepPasses#solve}). */
    static void solvePair(ContactSprings springs, SoftConstraints c, int j, SolverBodies bodies, boolean useBias) {
        double[] d = c.data;
        int[] info = c.info;
        int at1 = j * INFO_STRIDE;
        int at2 = at1 + INFO_STRIDE;
        int s1a = info[at1 + SLOT_A];
        int s1b = info[at1 + SLOT_B];
        int s2a = info[at2 + SLOT_A];
        int s2b = info[at2 + SLOT_B];
        int flags1 = info[at1 + FLAGS];
        int flags2 = info[at2 + FLAGS];
        int base1 = info[at1 + OFFSET];
        int base2 = info[at2 + OFFSET];
        double[] v = bodies.v;
        double v1ax = v[s1a * VELOCITY + VX];
        double v1ay = v[s1a * VELOCITY + VY];
        double w1a = v[s1a * VELOCITY + W];
        double v1bx = v[s1b * VELOCITY + VX];
        double v1by = v[s1b * VELOCITY + VY];
        double w1b = v[s1b * VELOCITY + W];
        double v2ax = v[s2a * VELOCITY + VX];
        double v2ay = v[s2a * VELOCITY + VY];
        double w2a = v[s2a * VELOCITY + W];
        double v2bx = v[s2b * VELOCITY + VX];
        double v2by = v[s2b * VELOCITY + VY];
        double w2b = v[s2b * VELOCITY + W];
        double n1x = d[base1 + NORMAL_X];
        double n1y = d[base1 + NORMAL_Y];
        double n2x = d[base2 + NORMAL_X];
        double n2y = d[base2 + NORMAL_Y];
        double p1ax = d[base1 + PUSH_AX];
        double p1ay = d[base1 + PUSH_AY];
        double p1bx = d[base1 + PUSH_BX];
        double p1by = d[base1 + PUSH_BY];
        double p2ax = d[base2 + PUSH_AX];
        double p2ay = d[base2 + PUSH_AY];
        double p2bx = d[base2 + PUSH_BX];
        double p2by = d[base2 + PUSH_BY];
        boolean track1 = useBias && (flags1 & BOUNCY) != 0;
        boolean track2 = useBias && (flags2 & BOUNCY) != 0;
        int n = flags1 & POINT_COUNT_MASK;
        for (int i = 0; i < n; i++) {
            int q1 = base1 + HEADER + i * POINT;
            int q2 = base2 + HEADER + i * POINT;
            double sep1 = d[q1 + CURRENT_SEPARATION];
            double sep2 = d[q2 + CURRENT_SEPARATION];
            double vn1 = ((v1bx - v1ax) * n1x + (v1by - v1ay) * n1y) + (w1b * d[q1 + ARM_NB] - w1a * d[q1 + ARM_NA]);
            double vn2 = ((v2bx - v2ax) * n2x + (v2by - v2ay) * n2y) + (w2b * d[q2 + ARM_NB] - w2a * d[q2 + ARM_NA]);
            double delta1 = useBias ? springs.biasedDelta(d, base1, q1, sep1, vn1, track1)
                    : springs.relaxedDelta(d, q1, sep1, vn1);
            double delta2 = useBias ? springs.biasedDelta(d, base2, q2, sep2, vn2, track2)
                    : springs.relaxedDelta(d, q2, sep2, vn2);
            v1ax -= p1ax * delta1;
            v1ay -= p1ay * delta1;
            w1a -= d[q1 + TURN_NA] * delta1;
            v1bx += p1bx * delta1;
            v1by += p1by * delta1;
            w1b += d[q1 + TURN_NB] * delta1;
            v2ax -= p2ax * delta2;
            v2ay -= p2ay * delta2;
            w2a -= d[q2 + TURN_NA] * delta2;
            v2bx += p2bx * delta2;
            v2by += p2by * delta2;
            w2b += d[q2 + TURN_NB] * delta2;
        }
        double friction1 = d[base1 + FRICTION];
        double friction2 = d[base2 + FRICTION];
        for (int i = 0; i < n; i++) {
            int q1 = base1 + HEADER + i * POINT;
            int q2 = base2 + HEADER + i * POINT;
            // the tangent t = (ny, −nx)
            double vt1 = ((v1bx - v1ax) * n1y + (v1by - v1ay) * -n1x) + (w1b * d[q1 + ARM_TB] - w1a * d[q1 + ARM_TA]);
            double vt2 = ((v2bx - v2ax) * n2y + (v2by - v2ay) * -n2x) + (w2b * d[q2 + ARM_TB] - w2a * d[q2 + ARM_TA]);
            double delta1 = ContactSprings.tangentDelta(d, q1, vt1, friction1);
            double delta2 = ContactSprings.tangentDelta(d, q2, vt2, friction2);
            // the tangent push (m·ny, −m·nx): the normal push's products swapped, one negated
            v1ax -= p1ay * delta1;
            v1ay += p1ax * delta1;
            w1a -= d[q1 + TURN_TA] * delta1;
            v1bx += p1by * delta1;
            v1by -= p1bx * delta1;
            w1b += d[q1 + TURN_TB] * delta1;
            v2ax -= p2ay * delta2;
            v2ay += p2ax * delta2;
            w2a -= d[q2 + TURN_TA] * delta2;
            v2bx += p2by * delta2;
            v2by -= p2bx * delta2;
            w2b += d[q2 + TURN_TB] * delta2;
        }
        SoftStepPasses.store(flags1, s1a, s1b, bodies, v1ax, v1ay, w1a, v1bx, v1by, w1b);
        SoftStepPasses.store(flags2, s2a, s2b, bodies, v2ax, v2ay, w2a, v2bx, v2by, w2b);
    }
}
