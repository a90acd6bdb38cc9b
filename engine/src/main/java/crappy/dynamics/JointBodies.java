package crappy.dynamics;

import crappy.math.DMath;
import java.util.Arrays;

/**
 * The joint stage's scratch: every body a joint can move, in the order the joints (in id order)
 * meet them, with its pose and velocity at the start of the stage. From them it gives the pose the
 * body had at the start of the iteration, before integration moved it by about h·v (exactly, for
 * one semi-implicit Euler sub-step): rigid joints push along their directions there, as SHAKE does,
 * which is what keeps a rigid pendulum's energy (pushing along the directions at the end of the
 * step would take a little of the motion out at every iteration). After the position passes each
 * body's velocity gains its displacement over the iteration's length, Δv = Δx/h and Δω = Δθ/h, so
 * a rigid joint's correction is motion the body really made (position-based dynamics).
 */
final class JointBodies {
    private Body[] bodies = new Body[16];
    private double[] startX = new double[16];
    private double[] startY = new double[16];
    private double[] startAngle = new double[16];
    private double[] earlierX = new double[16];
    private double[] earlierY = new double[16];
    private double[] earlierCos = new double[16];
    private double[] earlierSin = new double[16];
    private int count;
    /** Slot + 1 of each body, by {@link Body#index() index} (0: not met yet). */
    private int[] slotByIndex = new int[16];

    /**
     * Records {@code b}'s pose the first time the stage meets it, and its pose one iteration of
     * length {@code h} earlier (back along its velocity); bodies no joint can move are skipped.
     */
    void add(Body b, double h) {
        if (b.solverInverseMass() == 0.0 && b.solverInverseInertia() == 0.0) {
            return;
        }
        int index = b.index;
        if (index >= slotByIndex.length) {
            slotByIndex = Arrays.copyOf(slotByIndex, Math.max(index + 1, 2 * slotByIndex.length));
        }
        if (slotByIndex[index] != 0) {
            return;
        }
        if (count == bodies.length) {
            int cap = 2 * count;
            bodies = Arrays.copyOf(bodies, cap);
            startX = Arrays.copyOf(startX, cap);
            startY = Arrays.copyOf(startY, cap);
            startAngle = Arrays.copyOf(startAngle, cap);
            earlierX = Arrays.copyOf(earlierX, cap);
            earlierY = Arrays.copyOf(earlierY, cap);
            earlierCos = Arrays.copyOf(earlierCos, cap);
            earlierSin = Arrays.copyOf(earlierSin, cap);
        }
        bodies[count] = b;
        startX[count] = b.cx;
        startY[count] = b.cy;
        startAngle[count] = b.angle;
        earlierX[count] = b.cx - h * b.vx;
        earlierY[count] = b.cy - h * b.vy;
        double turn = h * b.w;
        // cos and sin of (angle − h·ω) from the body's own, exact when it does not turn
        double c = turn == 0.0 ? 1.0 : DMath.cos(turn);
        double sn = turn == 0.0 ? 0.0 : DMath.sin(turn);
        earlierCos[count] = b.cos * c + b.sin * sn;
        earlierSin[count] = b.sin * c - b.cos * sn;
        slotByIndex[index] = ++count;
    }

    /** The slot of {@code b}, or −1 when the stage does not move it. */
    int slotOf(Body b) {
        int index = b.index;
        return index < slotByIndex.length ? slotByIndex[index] - 1 : -1;
    }

    double earlierX(int slot) {
        return earlierX[slot];
    }

    double earlierY(int slot) {
        return earlierY[slot];
    }

    double earlierCos(int slot) {
        return earlierCos[slot];
    }

    double earlierSin(int slot) {
        return earlierSin[slot];
    }

    /** Adds every body's displacement since {@link #add} over {@code h} to its velocity, and releases the slots. */
    void finish(double h) {
        for (int s = 0; s < count; s++) {
            Body b = bodies[s];
            b.vx += (b.cx - startX[s]) / h;
            b.vy += (b.cy - startY[s]) / h;
            b.w += (b.angle - startAngle[s]) / h;
            slotByIndex[b.index] = 0;
            bodies[s] = null;
        }
        count = 0;
    }
}
