package crappy.dynamics;

import java.util.Arrays;

/**
 * The soft step's contact constraints for one iteration: the solvable contacts of a
 * {@link ContactSet}, laid out once per iteration in the compact form the soft step's passes read
 * and prepared straight into it ({@link SoftPreparation}), their impulses read back once after its
 * last sub-step ({@link ContactSolver}'s finish, which also makes the warm-start store).
 *
 * <p>Why a layout of its own: an iteration of the soft step sweeps its contacts many times (per
 * sub-step a warm start, the biased passes and a relax pass: 12 sweeps at 4 sub-steps and one
 * pass). The {@link ContactSet} keeps every contact at its fixed {@link ContactSet#STRIDE} of 68
 * values, most of which only the other solver's prepare and position passes read, with the body
 * slots, point counts, flags and approach velocities in arrays of their own; a pass here reads two
 * arrays, front to back, and nothing else but the slots' velocities:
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
 * order, which is equivalent to contact order; {@link #constraintOf} maps a contact to its
 * constraint, so prepare and finish walk the contacts in contact order (the warm-start cache's)
 * and write or read each constraint in place. Every value is computed as the other solver's
 * prepare computes it into the {@link ContactSet}, and the passes do the same arithmetic, so
 * neither layout nor order changes a result. Arrays grow and are reused.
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
    /** Each contact's constraint, by its index in the {@link ContactSet}; −1 for one that is not solvable. */
    private int[] constraintOf = new int[16];

    /**
     * Lays out the contacts {@code order[0..n)} of {@code set} (of {@code set.count}), in that
     * order: each constraint's slots, flags (the first of each of its pairs marked {@link #PAIRED})
     * and where its values start, and its spring from {@code springs}. The rest of each
     * constraint's values are written where they belong by {@link SoftPreparation#prepare}.
     */
    void layout(ContactSet set, int[] order, boolean[] pairedWithNext, int n, ContactSprings springs) {
        reserve(n, set.count);
        count = n;
        Arrays.fill(constraintOf, 0, set.count, -1);
        int at = 0;
        for (int j = 0; j < n; j++) {
            int k = order[j];
            constraintOf[k] = j;
            int points = set.pointCount[k];
            int c = j * INFO_STRIDE;
            info[c + SLOT_A] = set.slotA[k];
            info[c + SLOT_B] = set.slotB[k];
            int flags = flags(set, k, points);
            info[c + FLAGS] = flags | (pairedWithNext[j] ? PAIRED : 0);
            info[c + OFFSET] = at;
            springs.write(data, at, (flags & STIFF) != 0);
            at += HEADER + points * POINT;
        }
    }

    private static int flags(ContactSet set, int k, int points) {
        boolean movesA = set.movesA[k];
        boolean movesB = set.movesB[k];
        return points | (movesA ? MOVES_A : 0) | (movesB ? MOVES_B : 0) | (movesA && movesB ? 0 : STIFF)
                | (set.restitution[k] != 0.0 ? BOUNCY : 0);
    }

    /** The constraint contact {@code k} of the laid-out set was given, or −1 (not solvable). */
    int constraintOf(int k) {
        return constraintOf[k];
    }

    /** Where constraint {@code j}'s values start in {@link #data}. */
    int offset(int j) {
        return info[j * INFO_STRIDE + OFFSET];
    }

    /** The header of the constraint whose values start at {@code at}, all but its spring. */
    void writeHeader(int at, double nx, double ny, double friction, double restitution, double mA, double mB,
            double iA, double iB) {
        data[at + NORMAL_X] = nx;
        data[at + NORMAL_Y] = ny;
        data[at + FRICTION] = friction;
        data[at + RESTITUTION] = restitution;
        data[at + PUSH_AX] = mA * nx;
        data[at + PUSH_AY] = mA * ny;
        data[at + PUSH_BX] = mB * nx;
        data[at + PUSH_BY] = mB * ny;
        data[at + INV_MASS_A] = mA;
        data[at + INV_MASS_B] = mB;
        data[at + INV_INERTIA_A] = iA;
        data[at + INV_INERTIA_B] = iB;
    }

    private void reserve(int n, int contacts) {
        if (constraintOf.length < contacts) {
            constraintOf = new int[Math.max(contacts, 2 * constraintOf.length)];
        }
        if (info.length < n * INFO_STRIDE) {
            int cap = Math.max(n, 2 * (info.length / INFO_STRIDE));
            info = Arrays.copyOf(info, cap * INFO_STRIDE);
            data = Arrays.copyOf(data, cap * (HEADER + ContactSet.MAX_POINTS * POINT));
            anchors = Arrays.copyOf(anchors, cap * ContactSet.MAX_POINTS * ANCHOR);
        }
    }
}
