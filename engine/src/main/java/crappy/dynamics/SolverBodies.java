package crappy.dynamics;

import java.util.Arrays;

/**
 * The contact solver's scratch state for the bodies of one solve: a slot per body met, in the order
 * the contacts meet them, holding its velocity while the passes work on it, the velocity it started
 * the solve with, and the displacement position correction has given it so far. Flat arrays, so
 * the passes read velocities without touching Body objects; the slots are released when the
 * displacements are applied, at the end of every solve.
 */
final class SolverBodies {
    double[] vx = new double[16];
    double[] vy = new double[16];
    double[] w = new double[16];
    double[] dx = new double[16];
    double[] dy = new double[16];
    double[] da = new double[16];
    boolean[] moved = new boolean[16];
    private double[] startVx = new double[16];
    private double[] startVy = new double[16];
    private double[] startW = new double[16];
    /** The soft step's view of each slot's motion since the contacts were found: see {@link #measureDisplacements}. */
    double[] shiftX = new double[16];
    double[] shiftY = new double[16];
    /** cos Δθ − 1 and sin Δθ of the turn since the contacts were found. */
    double[] turnCosMinusOne = new double[16];
    double[] turnSin = new double[16];
    private double[] startCx = new double[16];
    private double[] startCy = new double[16];
    private double[] startAngle = new double[16];
    private Body[] bodies = new Body[16];
    private int slots;
    /** Slot + 1 of each body in this solve, by {@link Body#index() index} (0: none yet). */
    private int[] slotByIndex = new int[16];

    /** Starts a solve over bodies with indexes up to {@code maxBodyIndex}. */
    void begin(int maxBodyIndex) {
        if (slotByIndex.length < maxBodyIndex + 1) {
            slotByIndex = Arrays.copyOf(slotByIndex, Math.max(maxBodyIndex + 1, 2 * slotByIndex.length));
        }
    }

    /** How many slots the solve has taken so far. */
    int slotCount() {
        return slots;
    }

    /** The slot of {@code b}, taken (with its current velocity) the first time the solve meets it. */
    int slotOf(Body b) {
        int index = b.index;
        int slot = slotByIndex[index] - 1;
        if (slot >= 0) {
            return slot;
        }
        if (slots == vx.length) {
            grow(2 * slots);
        }
        slot = slots++;
        slotByIndex[index] = slot + 1;
        bodies[slot] = b;
        vx[slot] = b.vx;
        vy[slot] = b.vy;
        w[slot] = b.w;
        startVx[slot] = b.vx;
        startVy[slot] = b.vy;
        startW[slot] = b.w;
        startCx[slot] = b.centerX();
        startCy[slot] = b.centerY();
        startAngle[slot] = b.angle;
        shiftX[slot] = 0.0;
        shiftY[slot] = 0.0;
        turnCosMinusOne[slot] = 0.0;
        turnSin[slot] = 0.0;
        return slot;
    }

    private void grow(int cap) {
        vx = Arrays.copyOf(vx, cap);
        vy = Arrays.copyOf(vy, cap);
        w = Arrays.copyOf(w, cap);
        startVx = Arrays.copyOf(startVx, cap);
        startVy = Arrays.copyOf(startVy, cap);
        startW = Arrays.copyOf(startW, cap);
        dx = Arrays.copyOf(dx, cap);
        dy = Arrays.copyOf(dy, cap);
        da = Arrays.copyOf(da, cap);
        moved = Arrays.copyOf(moved, cap);
        shiftX = Arrays.copyOf(shiftX, cap);
        shiftY = Arrays.copyOf(shiftY, cap);
        turnCosMinusOne = Arrays.copyOf(turnCosMinusOne, cap);
        turnSin = Arrays.copyOf(turnSin, cap);
        startCx = Arrays.copyOf(startCx, cap);
        startCy = Arrays.copyOf(startCy, cap);
        startAngle = Arrays.copyOf(startAngle, cap);
        bodies = Arrays.copyOf(bodies, cap);
    }

    /** Writes the slots' velocities back to their bodies; the slots stay for the position stages. */
    void storeVelocities() {
        for (int s = 0; s < slots; s++) {
            Body b = bodies[s];
            b.vx = vx[s];
            b.vy = vy[s];
            b.w = w[s];
        }
    }

    /** The soft step, after its sub-step integrated velocities: the slots take their bodies' velocities. */
    void loadVelocities() {
        for (int s = 0; s < slots; s++) {
            Body b = bodies[s];
            vx[s] = b.vx;
            vy[s] = b.vy;
            w[s] = b.w;
        }
    }

    /**
     * The soft step, after its sub-step integrated positions: each slot's shift of the centre of
     * mass and turn since the contacts were found, from which the passes estimate every point's
     * current separation without colliding again.
     */
    void measureDisplacements() {
        for (int s = 0; s < slots; s++) {
            Body b = bodies[s];
            shiftX[s] = b.centerX() - startCx[s];
            shiftY[s] = b.centerY() - startCy[s];
            double turn = b.angle - startAngle[s];
            turnCosMinusOne[s] = SmallTurn.cosMinusOne(turn);
            turnSin[s] = SmallTurn.sin(turn);
        }
    }

    /** From now on {@link #displaceByVelocityChange} measures the change from the slots' current velocities. */
    void restartVelocityChange() {
        for (int s = 0; s < slots; s++) {
            startVx[s] = vx[s];
            startVy[s] = vy[s];
            startW[s] = w[s];
        }
    }

    /**
     * {@link ImpulseTiming#THIS_ITERATION}: every body whose velocity the velocity passes changed
     * (read from the bodies) is also moved by that change times {@code scale} (= f·H).
     */
    void displaceByVelocityChange(double scale) {
        for (int s = 0; s < slots; s++) {
            Body b = bodies[s];
            double ddx = (b.vx - startVx[s]) * scale;
            double ddy = (b.vy - startVy[s]) * scale;
            double dda = (b.w - startW[s]) * scale;
            if (ddx != 0.0 || ddy != 0.0 || dda != 0.0) {
                moved[s] = true;
                dx[s] += ddx;
                dy[s] += ddy;
                da[s] += dda;
            }
        }
    }

    /** Moves every displaced body by its accumulated displacement and releases the slots. */
    void applyDisplacements() {
        for (int s = 0; s < slots; s++) {
            Body b = bodies[s];
            if (moved[s]) {
                b.moveBy(dx[s], dy[s], da[s]);
                moved[s] = false;
            }
            dx[s] = 0.0;
            dy[s] = 0.0;
            da[s] = 0.0;
            slotByIndex[b.index] = 0;
            bodies[s] = null;
        }
        slots = 0;
    }
}
