package crappy.dynamics;

import java.util.Arrays;

/**
 * The contact solver's scratch state for the bodies of one solve: a slot per body met, in the order
 * the contacts meet them, holding its velocity while the passes work on it, the velocity it started
 * the solve with, and the displacement position correction has given it so far. Flat arrays, so
 * the passes read velocities without touching Body objects; the slots are released when the
 * displacements are applied, at the end of every solve.
 *
 * <p>The velocities the passes read and write are interleaved, {@link #VELOCITY} values per slot
 * ({@link #VX}, {@link #VY}, {@link #W}): a constraint reads and writes all three of each of its
 * bodies, so they share a cache line, and one array's bounds are checked instead of three.
 */
final class SolverBodies {
    /** Values per slot in {@link #v}. */
    static final int VELOCITY = 3;
    static final int VX = 0;
    static final int VY = 1;
    static final int W = 2;
    /** Each slot's velocity at {@code slot · VELOCITY}: vx, vy, ω. */
    double[] v = new double[16 * VELOCITY];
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
        if (slots == dx.length) {
            grow(2 * slots);
        }
        slot = slots++;
        slotByIndex[index] = slot + 1;
        bodies[slot] = b;
        setVelocity(slot, b);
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

    private void setVelocity(int slot, Body b) {
        int at = slot * VELOCITY;
        v[at + VX] = b.vx;
        v[at + VY] = b.vy;
        v[at + W] = b.w;
    }

    private void grow(int cap) {
        v = Arrays.copyOf(v, cap * VELOCITY);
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
            int at = s * VELOCITY;
            b.vx = v[at + VX];
            b.vy = v[at + VY];
            b.w = v[at + W];
        }
    }

    /** The soft step, after its sub-step integrated velocities: the slots take their bodies' velocities. */
    void loadVelocities() {
        for (int s = 0; s < slots; s++) {
            setVelocity(s, bodies[s]);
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
            int at = s * VELOCITY;
            startVx[s] = v[at + VX];
            startVy[s] = v[at + VY];
            startW[s] = v[at + W];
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
