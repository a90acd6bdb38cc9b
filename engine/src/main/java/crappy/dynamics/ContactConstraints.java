package crappy.dynamics;

import crappy.collision.Manifold;
import java.util.Arrays;

/**
 * The solver's constraints for one iteration's contacts, in colour order: one flat record per
 * contact ({@link #STRIDE} values: a header, then {@link #POINT_STRIDE} values per point) that
 * prepare writes once, straight into its place, and that the impacts, the warm start, every
 * velocity and position pass, the sliding flags, the cache and the readout then read and update in
 * place. Beside the records, in the same order, each constraint's solver body slots, point count,
 * which of its bodies the passes may move, and the contact it belongs to.
 *
 * <p>Order. The solvable contacts come first, colour by colour ({@link ContactColours}: no two
 * constraints of a colour push on the same movable body), each colour in contact (pair) order;
 * then the contacts the solver does not push on (sensors, pairs of immovable bodies), also in
 * contact order. Each contact knows its record ({@link ContactSet#record}), so the stages that work
 * in pair order (prepare, impacts, flags, cache) reach it without a search, and the passes sweep the
 * records front to back with no indirection. Consecutive constraints of a colour share no movable
 * body, so the processor overlaps them instead of waiting for one's velocities before the next.
 *
 * <p>Why records and not one array per value: the passes are scalar (the bodies' velocities are
 * gathered and scattered through slot indexes, which the JIT does not vectorise), and a record
 * keeps everything one contact's solve reads on a few adjacent cache lines. Arrays grow and are
 * reused, so a steady scene allocates nothing.
 */
final class ContactConstraints {
    static final int MAX_POINTS = Manifold.MAX_POINTS;
    // per contact: masses, normal, friction, slop; then per point the values below
    static final int INV_MASS_A = 0;
    static final int INV_MASS_B = 1;
    static final int INV_INERTIA_A = 2;
    static final int INV_INERTIA_B = 3;
    static final int NORMAL_X = 4;
    static final int NORMAL_Y = 5;
    static final int FRICTION = 6;
    /** Penetration left uncorrected: the smaller of the two bodies' {@link ContactSolver#slopFor} values. */
    static final int SLOP = 7;
    /** Inverse mass times the tangent and normal components, per body: an impulse's push. */
    static final int PUSH_TAX = 8;
    static final int PUSH_TAY = 9;
    static final int PUSH_TBX = 10;
    static final int PUSH_TBY = 11;
    static final int PUSH_NAX = 12;
    static final int PUSH_NAY = 13;
    static final int PUSH_NBX = 14;
    static final int PUSH_NBY = 15;
    /**
     * Two-point contacts: 1.0 when their normal impulses are solved together, the 2×2 effective
     * mass K (K11, K12, K22) and its inverse (M11, M12, M22).
     */
    static final int BLOCK = 16;
    static final int K11 = 17;
    static final int K12 = 18;
    static final int K22 = 19;
    static final int M11 = 20;
    static final int M12 = 21;
    static final int M22 = 22;
    static final int HEADER = 24;
    /** Contact point relative to each centre of mass, world axes. */
    static final int R_AX = 0;
    static final int R_AY = 1;
    static final int R_BX = 2;
    static final int R_BY = 3;
    static final int NORMAL_MASS = 4;
    static final int TANGENT_MASS = 5;
    /** Accumulated impulses: warm-started from the last iteration, clamped in total (not per pass). */
    static final int NORMAL_IMPULSE = 6;
    static final int TANGENT_IMPULSE = 7;
    static final int MAX_NORMAL_IMPULSE = 8;
    /** How fast the point may still approach in the velocity passes ({@link ContactPreparation}). */
    static final int ALLOWANCE = 9;
    static final int SEPARATION = 10;
    /** Tangential slip since static friction last held, measured between the anchored material points. */
    static final int SLIP = 11;
    /** 1.0 while a static-friction anchor holds (anchored and not sliding), else 0.0. */
    static final int HOLDING = 12;
    /** Inverse inertia times r × t and r × n for each body: how an impulse along t or n turns it. */
    static final int TURN_TA = 13;
    static final int TURN_TB = 14;
    static final int TURN_NA = 15;
    static final int TURN_NB = 16;
    /** r × t and r × n for each body: how its spin moves the point along t or n. */
    static final int ARM_TA = 17;
    static final int ARM_TB = 18;
    static final int ARM_NA = 19;
    static final int ARM_NB = 20;
    static final int POINT_STRIDE = 21;
    static final int STRIDE = HEADER + MAX_POINTS * POINT_STRIDE;

    double[] data = new double[16 * STRIDE];
    /** Constraints in all, and the first {@link #solvable} of them the solver pushes on. */
    int count;
    int solvable;
    /** Constraints of colour c are {@code [colourStart[c], colourStart[c + 1])}; the last colour is the overflow. */
    final int[] colourStart = new int[ContactColours.GROUPS + 1];
    // per constraint
    /** The contact (index in the {@link ContactSet}) the constraint belongs to. */
    int[] contact = new int[16];
    int[] pointCount = new int[16];
    /** Each body's slot in {@link SolverBodies}, for the solvable constraints. */
    int[] slotA = new int[16];
    int[] slotB = new int[16];
    /** Whether the passes may move each body (a solver inverse mass or inertia above zero): immovable bodies are never written. */
    boolean[] movesA = new boolean[16];
    boolean[] movesB = new boolean[16];

    /** Offset of constraint {@code j}'s point {@code i} in {@link #data}. */
    static int point(int j, int i) {
        return j * STRIDE + HEADER + i * POINT_STRIDE;
    }

    /**
     * Places every contact of {@code set} (coloured as it was added): the colours' starts, each
     * contact's record ({@link ContactSet#record}) and each record's contact, point count and movable
     * flags. Writes no record values: prepare does, in place.
     */
    void layout(ContactSet set) {
        int n = set.count;
        if (contact.length < n) {
            grow(Math.max(n, 2 * contact.length));
        }
        set.colours.starts(colourStart);
        count = n;
        solvable = colourStart[ContactColours.UNSOLVED];
        for (int k = 0; k < n; k++) {
            int j = colourStart[set.colour[k]] + set.rank[k];
            set.record[k] = j;
            contact[j] = k;
            pointCount[j] = set.pointCount[k];
            movesA[j] = set.bodyA[k].solverMovable();
            movesB[j] = set.bodyB[k].solverMovable();
        }
    }

    private void grow(int n) {
        data = Arrays.copyOf(data, n * STRIDE);
        contact = Arrays.copyOf(contact, n);
        pointCount = Arrays.copyOf(pointCount, n);
        slotA = Arrays.copyOf(slotA, n);
        slotB = Arrays.copyOf(slotB, n);
        movesA = Arrays.copyOf(movesA, n);
        movesB = Arrays.copyOf(movesB, n);
    }
}
