package crappy.dynamics;

import java.util.Arrays;

/**
 * Graph colouring of one iteration's contacts, assigned as the narrow phase adds each one: a
 * contact the solver pushes on takes the lowest of {@link #COLOURS} colours in which neither of its
 * movable bodies is yet, and its rank among that colour's contacts so far; so when the narrow
 * phase is done every contact's place in the colour-ordered {@link ContactConstraints} is known
 * without sorting or copying. A contact for which every colour is taken goes to the overflow group,
 * solved after the colours; contacts the solver does not push on go to the unsolved group, last.
 *
 * <p>Bodies the solver cannot move (static, kinematic, frozen) do not count: the passes never
 * write them, so all the contacts on one floor may share a colour.
 *
 * <p>Deterministic because colours are assigned greedily in contact (pair id) order and each group
 * keeps that order.
 */
final class ContactColours {
    /** Colours tried before a contact overflows (as many as Box2D v3 uses). */
    static final int COLOURS = 24;
    static final int OVERFLOW = COLOURS;
    static final int UNSOLVED = COLOURS + 1;
    static final int GROUPS = COLOURS + 2;

    /** Bit c of {@code taken[index]}: the body of that {@link Body#index index} is in colour c. */
    private int[] taken = new int[16];
    /** The indexes with a colour marked, so that {@link #clear} visits only them. */
    private int[] marked = new int[16];
    private int markedCount;
    private final int[] size = new int[GROUPS];

    /** Forgets every colour. */
    void clear() {
        for (int m = 0; m < markedCount; m++) {
            taken[marked[m]] = 0;
        }
        markedCount = 0;
        Arrays.fill(size, 0);
    }

    /**
     * The group of a contact between {@code a} and {@code b} (solved when {@code solved}): a colour,
     * {@link #OVERFLOW} or {@link #UNSOLVED}; the colour is marked on both movable bodies.
     */
    int assign(Body a, Body b, boolean solved) {
        if (!solved) {
            return UNSOLVED;
        }
        int ia = a.solverMovable() ? a.index : -1;
        int ib = b.solverMovable() ? b.index : -1;
        ensure(Math.max(a.index, b.index));
        int busy = (ia >= 0 ? taken[ia] : 0) | (ib >= 0 ? taken[ib] : 0);
        int c = Integer.numberOfTrailingZeros(~busy);
        if (c >= COLOURS) {
            return OVERFLOW;
        }
        int bit = 1 << c;
        if (ia >= 0) {
            mark(ia, bit);
        }
        if (ib >= 0) {
            mark(ib, bit);
        }
        return c;
    }

    private void mark(int index, int bit) {
        if (taken[index] == 0) {
            if (markedCount == marked.length) {
                marked = Arrays.copyOf(marked, 2 * markedCount);
            }
            marked[markedCount++] = index;
        }
        taken[index] |= bit;
    }

    /** The rank of the next contact of {@code group} in it, counting it. */
    int nextRank(int group) {
        return size[group]++;
    }

    /** Each group's first place in the colour order, {@code start[GROUPS]} the total. */
    void starts(int[] start) {
        start[0] = 0;
        for (int g = 0; g < GROUPS; g++) {
            start[g + 1] = start[g] + size[g];
        }
    }

    private void ensure(int index) {
        if (index >= taken.length) {
            taken = Arrays.copyOf(taken, Math.max(index + 1, 2 * taken.length));
        }
    }
}
