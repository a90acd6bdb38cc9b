package crappy.dynamics;

import static crappy.dynamics.ContactSet.ARM_NA;
import static crappy.dynamics.ContactSet.ARM_NB;
import static crappy.dynamics.ContactSet.ARM_TA;
import static crappy.dynamics.ContactSet.ARM_TB;
import static crappy.dynamics.ContactSet.HOLDING;
import static crappy.dynamics.ContactSet.MAX_POINTS;
import static crappy.dynamics.ContactSet.NORMAL_MASS;
import static crappy.dynamics.ContactSet.NORMAL_X;
import static crappy.dynamics.ContactSet.NORMAL_Y;
import static crappy.dynamics.ContactSet.PUSH_NAX;
import static crappy.dynamics.ContactSet.PUSH_TAX;
import static crappy.dynamics.ContactSet.SEPARATION;
import static crappy.dynamics.ContactSet.SLIP;
import static crappy.dynamics.ContactSet.SLOP;
import static crappy.dynamics.ContactSet.STRIDE;
import static crappy.dynamics.ContactSet.TANGENT_MASS;
import static crappy.dynamics.ContactSet.TURN_NA;
import static crappy.dynamics.ContactSet.TURN_NB;
import static crappy.dynamics.ContactSet.TURN_TA;
import static crappy.dynamics.ContactSet.TURN_TB;

/**
 * The solver's position stage over the solvable contacts of a {@link ContactSet}: penetration
 * correction, non-linear Gauss–Seidel style. Each pass estimates every point's current separation
 * from the displacements made so far (linearised in the rotation) and moves both bodies apart along
 * the normal by {@code rate} of the penetration beyond the slop, at most {@code maxCorrection};
 * points whose static-friction anchor holds are moved back along the tangent the same way. Reads
 * the contacts' separations, slips and sliding flags (set after the velocity stages); writes the
 * displacements of {@link SolverBodies}.
 */
final class PositionPasses {
    private PositionPasses() {
    }

    static void correct(ContactSet set, int[] order, int count, SolverBodies bodies, int passes, double rate,
            double maxCorrection) {
        double[] d = set.data;
        for (int j = 0; j < count; j++) {
            int k = order[j];
            for (int i = 0; i < set.pointCount[k]; i++) {
                int q = k * MAX_POINTS + i;
                d[ContactSet.point(k, i) + HOLDING] = set.anchored[q] && !set.sliding[q] ? 1.0 : 0.0;
            }
        }
        for (int pass = 0; pass < passes; pass++) {
            for (int j = 0; j < count; j++) {
                correctContact(set, order[j], bodies, rate, maxCorrection);
            }
        }
    }

    private static void correctContact(ContactSet set, int k, SolverBodies bodies, double rate,
            double maxCorrection) {
        int base = k * STRIDE;
        int sa = set.slotA[k];
        int sb = set.slotB[k];
        int n = set.pointCount[k];
        double[] d = set.data;
        double[] dx = bodies.dx;
        double[] dy = bodies.dy;
        double[] da = bodies.da;
        double nx = d[base + NORMAL_X];
        double ny = d[base + NORMAL_Y];
        double slop = d[base + SLOP];
        boolean movesA = set.movesA[k];
        boolean movesB = set.movesB[k];
        for (int i = 0; i < n; i++) {
            int p = ContactSet.point(k, i);
            // relative displacement of the point so far, linearised in the turns
            double relX = dx[sb] - dx[sa];
            double relY = dy[sb] - dy[sa];
            double s = d[p + SEPARATION] + ((relX * nx + relY * ny) + (da[sb] * d[p + ARM_NB] - da[sa] * d[p + ARM_NA]));
            double wanted = rate * (s + slop);
            if (wanted < 0.0) {
                double corr = wanted < -maxCorrection ? -maxCorrection : wanted;
                double lambda = -corr * d[p + NORMAL_MASS];
                displace(d, base + PUSH_NAX, p + TURN_NA, p + TURN_NB, sa, sb, movesA, movesB, lambda, bodies);
            }
            if (d[p + HOLDING] != 0.0) {
                // along the tangent (ny, -nx); relY * -nx added is relY * nx subtracted, to the bit
                double st = d[p + SLIP] + ((relX * ny - relY * nx) + (da[sb] * d[p + ARM_TB] - da[sa] * d[p + ARM_TA]));
                double corrT = VelocityPasses.clampSymmetric(rate * st, maxCorrection);
                double lambda = -corrT * d[p + TANGENT_MASS];
                displace(d, base + PUSH_TAX, p + TURN_TA, p + TURN_TB, sa, sb, movesA, movesB, lambda, bodies);
            }
        }
    }

    /**
     * Moves A back and B forward by {@code lambda} along one direction: {@code push} indexes that
     * direction's four inverse-mass components (A x, A y, B x, B y), {@code turnA}/{@code turnB}
     * the matching turns. Bodies that cannot move are left alone (and not marked as moved).
     */
    private static void displace(double[] d, int push, int turnA, int turnB, int sa, int sb, boolean movesA,
            boolean movesB, double lambda, SolverBodies bodies) {
        if (movesA) {
            bodies.moved[sa] = true;
            bodies.dx[sa] -= d[push] * lambda;
            bodies.dy[sa] -= d[push + 1] * lambda;
            bodies.da[sa] -= d[turnA] * lambda;
        }
        if (movesB) {
            bodies.moved[sb] = true;
            bodies.dx[sb] += d[push + 2] * lambda;
            bodies.dy[sb] += d[push + 3] * lambda;
            bodies.da[sb] += d[turnB] * lambda;
        }
    }
}
