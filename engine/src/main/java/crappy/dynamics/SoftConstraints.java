package crappy.dynamics;

import java.util.Arrays;

/**
 * The soft step's contact constraints for one iteration: the solvable contacts of a
 * {@link ContactSet}, packed once after prepare into the compact layout the soft step's passes
 * read, and their impulses written back once after its last sub-step.
 *
 * <p>Why a copy: an iteration of the soft step sweeps its contacts many times (per sub-step a warm
 * start, the biased passes and a relax pass: 12 sweeps at 4 sub-steps and one pass), against one
 * gather and one scatter. The {@link ContactSet} keeps every contact at its fixed
 * {@link ContactSet#STRIDE} of 68 values, most of which only prepare, the position passes and the
 * warm-start store read, with the body slots, point counts, flags and approach velocities in
 * arrays of their own; a pass here reads two arrays, front to back, and nothing else but the
 * slots' velocities:
 * <ul>
 * <li>{@link #info}, per constraint: both bodies' {@link SolverBodies} slots, the point count
 * and flags, and where its values start in {@link #data};</li>
 * <li>{@link #data}, constraint after constraint with no gap (a one-point contact takes
 * {@link #HEADER} + {@link #POINT} values, not room for two points): the normal, friction,
 * restitution, masses and spring, then per point its current separation, arms, effective masses,
 * impulses and fastest approach;</li>
 * </ul>
 * and {@link #anchors} holds what only the separation estimate and the warm start read: each
 * point's narrow-phase separation and anchors. The constraints are in {@link SoftSchedule}'s
 * order, which is equivalent to contact order. Every value is copied bit for bit and the passes
 * do the same arithmetic as on the {@link ContactSet}, so neither layout nor order changes a
 * result. Arrays grow and are reused.
 */
final class SoftConstraints {
    // info, per constraint
    static final int SLOT_A = 0;
    static final int SLOT_B = 1;
    static final int FLAGS = 2;
    static final int OFFSET = 3;
    static final int INFO_STRIDE = 4;
    /** Low bits of the flags: the point count (1 or 2). */
    static final int POINT_COUNT_MASK = 3;
    /** The solver can move body A (B): only then are its velocities written ({@link ContactSet#movesA}). */
    static final int MOVES_A = 4;
    static final int MOVES_B = 8;
    /** Either body cannot move: the stiffer spring ({@link SoftStepPasses#prepare}). */
    static final int STIFF = 16;
    /** The contact bounces (restitution above zero): its fastest approach is kept. */
    static final int BOUNCY = 32;
    /**
     * Solved together with the next constraint, which has the same point count and shares no
     * slot either writes ({@link SoftSchedule}, {@link PairedSoftPasses}).
     */
    static final int PAIRED = 64;
    // data, per constraint: the header, then POINT values per point
    static final int NORMAL_X = 0;
    static final int NORMAL_Y = 1;
    static final int FRICTION = 2;
    static final int RESTITUTION = 3;
    /**
     * Inverse mass times the normal's components, per body: a normal impulse's push. A tangent
     * impulse's push is the same pair turned (t = (ny, −nx)), so it is not stored.
     */
    static final int PUSH_AX = 4;
    static final int PUSH_AY = 5;
    static final int PUSH_BX = 6;
    static final int PUSH_BY = 7;
    static final int INV_MASS_A = 8;
    static final int INV_MASS_B = 9;
    static final int INV_INERTIA_A = 10;
    static final int INV_INERTIA_B = 11;
    /**
     * The constraint's spring for this iteration's sub-steps, chosen once when packed
     * ({@link ContactSprings#write}): the push rate σ·β, the mass scale σ and the impulse scale ι.
     */
    static final int SPRING_PUSH_RATE = 12;
    static final int SPRING_MASS_SCALE = 13;
    static final int SPRING_KEEP = 14;
    static final int HEADER = 15;
    // per point, after the header
    static final int CURRENT_SEPARATION = 0;
    static final int ARM_NA = 1;
    static final int ARM_NB = 2;
    static final int NORMAL_MASS = 3;
    static final int NORMAL_IMPULSE = 4;
    static final int MAX_NORMAL_IMPULSE = 5;
    static final int TURN_NA = 6;
    static final int TURN_NB = 7;
    static final int ARM_TA = 8;
    static final int ARM_TB = 9;
    static final int TANGENT_MASS = 10;
    static final int TANGENT_IMPULSE = 11;
    static final int TURN_TA = 12;
    static final int TURN_TB = 13;
    /** The least normal velocity a biased pass met before solving (restitution), from prepare's approach. */
    static final int APPROACH = 14;
    static final int POINT = 15;
    // anchors, per point at (constraint · MAX_POINTS + point) · ANCHOR: the narrow phase's
    // separation and the anchors about each centre of mass, world axes, which only the separation
    // estimate and the warm start read, so the passes' stream does not carry them
    static final int SEPARATION = 0;
    static final int R_AX = 1;
    static final int R_AY = 2;
    static final int R_BX = 3;
    static final int R_BY = 4;
    static final int ANCHOR = 5;

    int[] info = new int[16 * INFO_STRIDE];
    double[] data = new double[16 * (HEADER + ContactSet.MAX_POINTS * POINT)];
    double[] anchors = new double[16 * ContactSet.MAX_POINTS * ANCHOR];
    int count;
    /** Each constraint's contact in the {@link ContactSet}, for the scatter. */
    private int[] contact = new int[16];

    /**
     * Packs the contacts {@code order[0..n)} of {@code set}, prepared, in that order, the first of
     * each of its pairs marked {@link #PAIRED}, each with its spring from {@code springs}.
     */
    void gather(ContactSet set, int[] order, boolean[] pairedWithNext, int n, ContactSprings springs) {
        reserve(n);
        count = n;
        int at = 0;
        for (int j = 0; j < n; j++) {
            int k = order[j];
            contact[j] = k;
            int points = set.pointCount[k];
            int c = j * INFO_STRIDE;
            info[c + SLOT_A] = set.slotA[k];
            info[c + SLOT_B] = set.slotB[k];
            int flags = flags(set, k, points);
            info[c + FLAGS] = flags | (pairedWithNext[j] ? PAIRED : 0);
            info[c + OFFSET] = at;
            gatherHeader(set, k, at);
            springs.write(data, at, (flags & STIFF) != 0);
            for (int i = 0; i < points; i++) {
                gatherPoint(set, k, i, at + HEADER + i * POINT, (j * ContactSet.MAX_POINTS + i) * ANCHOR);
            }
            at += HEADER + points * POINT;
        }
    }

    private static int flags(ContactSet set, int k, int points) {
        boolean movesA = set.movesA[k];
        boolean movesB = set.movesB[k];
        return points | (movesA ? MOVES_A : 0) | (movesB ? MOVES_B : 0) | (movesA && movesB ? 0 : STIFF)
                | (set.restitution[k] != 0.0 ? BOUNCY : 0);
    }

    private void gatherHeader(ContactSet set, int k, int at) {
        double[] d = set.data;
        int base = k * ContactSet.STRIDE;
        data[at + NORMAL_X] = d[base + ContactSet.NORMAL_X];
        data[at + NORMAL_Y] = d[base + ContactSet.NORMAL_Y];
        data[at + FRICTION] = d[base + ContactSet.FRICTION];
        data[at + RESTITUTION] = set.restitution[k];
        data[at + PUSH_AX] = d[base + ContactSet.PUSH_NAX];
        data[at + PUSH_AY] = d[base + ContactSet.PUSH_NAY];
        data[at + PUSH_BX] = d[base + ContactSet.PUSH_NBX];
        data[at + PUSH_BY] = d[base + ContactSet.PUSH_NBY];
        data[at + INV_MASS_A] = d[base + ContactSet.INV_MASS_A];
        data[at + INV_MASS_B] = d[base + ContactSet.INV_MASS_B];
        data[at + INV_INERTIA_A] = d[base + ContactSet.INV_INERTIA_A];
        data[at + INV_INERTIA_B] = d[base + ContactSet.INV_INERTIA_B];
    }

    private void gatherPoint(ContactSet set, int k, int i, int p, int anchor) {
        double[] d = set.data;
        int from = ContactSet.point(k, i);
        data[p + CURRENT_SEPARATION] = d[from + ContactSet.SEPARATION];
        data[p + ARM_NA] = d[from + ContactSet.ARM_NA];
        data[p + ARM_NB] = d[from + ContactSet.ARM_NB];
        data[p + NORMAL_MASS] = d[from + ContactSet.NORMAL_MASS];
        data[p + NORMAL_IMPULSE] = d[from + ContactSet.NORMAL_IMPULSE];
        data[p + MAX_NORMAL_IMPULSE] = d[from + ContactSet.MAX_NORMAL_IMPULSE];
        data[p + TURN_NA] = d[from + ContactSet.TURN_NA];
        data[p + TURN_NB] = d[from + ContactSet.TURN_NB];
        data[p + ARM_TA] = d[from + ContactSet.ARM_TA];
        data[p + ARM_TB] = d[from + ContactSet.ARM_TB];
        data[p + TANGENT_MASS] = d[from + ContactSet.TANGENT_MASS];
        data[p + TANGENT_IMPULSE] = d[from + ContactSet.TANGENT_IMPULSE];
        data[p + TURN_TA] = d[from + ContactSet.TURN_TA];
        data[p + TURN_TB] = d[from + ContactSet.TURN_TB];
        data[p + APPROACH] = set.approachVelocity[k * ContactSet.MAX_POINTS + i];
        anchors[anchor + SEPARATION] = d[from + ContactSet.SEPARATION];
        anchors[anchor + R_AX] = d[from + ContactSet.R_AX];
        anchors[anchor + R_AY] = d[from + ContactSet.R_AY];
        anchors[anchor + R_BX] = d[from + ContactSet.R_BX];
        anchors[anchor + R_BY] = d[from + ContactSet.R_BY];
    }

    /** Writes every point's accumulated and largest normal impulse and its tangent impulse back to {@code set}. */
    void scatter(ContactSet set) {
        double[] d = set.data;
        for (int j = 0; j < count; j++) {
            int k = contact[j];
            int c = j * INFO_STRIDE;
            int points = info[c + FLAGS] & POINT_COUNT_MASK;
            for (int i = 0; i < points; i++) {
                int p = info[c + OFFSET] + HEADER + i * POINT;
                int to = ContactSet.point(k, i);
                d[to + ContactSet.NORMAL_IMPULSE] = data[p + NORMAL_IMPULSE];
                d[to + ContactSet.MAX_NORMAL_IMPULSE] = data[p + MAX_NORMAL_IMPULSE];
                d[to + ContactSet.TANGENT_IMPULSE] = data[p + TANGENT_IMPULSE];
            }
        }
    }

    private void reserve(int n) {
        if (contact.length < n) {
            int cap = Math.max(n, 2 * contact.length);
            contact = Arrays.copyOf(contact, cap);
            info = Arrays.copyOf(info, cap * INFO_STRIDE);
            data = Arrays.copyOf(data, cap * (HEADER + ContactSet.MAX_POINTS * POINT));
            anchors = Arrays.copyOf(anchors, cap * ContactSet.MAX_POINTS * ANCHOR);
        }
    }
}
