package crappy.dynamics;

import java.util.Arrays;

/**
 * The order the soft step sweeps its constraints in, and which neighbours in that order it solves
 * together: made once per iteration from the solvable contacts in contact order, and exactly
 * equivalent to contact order.
 *
 * <p>Why it changes no bit: a constraint reads the velocities of its two bodies' slots and writes
 * those of the movable ones, and nothing else another constraint touches. Two constraints that
 * share no slot that either of them writes therefore commute, so any order in which every
 * constraint still comes after each earlier (in contact order) one it shares a written slot with
 * gives Gauss–Seidel the same inputs at every step, and the same bits. This schedule is such an
 * order: each constraint's level is one more than the highest level of the earlier constraints it
 * depends on (read after write, write after read or write, per slot), and the constraints are
 * sorted by level, stably. Constraints of one level share no written slot, so neighbours of a level
 * with the same point count are marked as a pair ({@link SoftConstraints#PAIRED}): solved together,
 * their two dependency chains (each point waits on the velocities the previous one changed) are
 * independent work the processor overlaps, where in contact order a constraint mostly waits on the
 * one before it, which shares a body with it.
 *
 * <p>Arrays grow and are reused.
 */
final class SoftSchedule {
    /** The solvable contacts in schedule order. */
    int[] order = new int[16];
    /** Whether the contact at that place of {@link #order} is solved together with the next one. */
    boolean[] pairedWithNext = new boolean[16];
    private int[] level = new int[16];
    /** Per slot: the highest level that wrote it, and the highest that read it. */
    private int[] writtenAt = new int[16];
    private int[] readAt = new int[16];
    /** Per level (from 1): how many contacts, then where the level ends in {@link #order}; [0] stays 0. */
    private int[] levelStart = new int[16];
    /** Per level and point count (1 or 2): a contact of the level still waiting for a partner, or −1. */
    private final int[] waiting = new int[ContactSet.MAX_POINTS + 1];

    /** Schedules the contacts {@code contacts[0..n)} of {@code set}, given in contact order, whose slots are below {@code slots}. */
    void build(ContactSet set, int[] contacts, int n, int slots) {
        reserve(n, slots);
        Arrays.fill(writtenAt, 0, slots, 0);
        Arrays.fill(readAt, 0, slots, 0);
        int levels = 0;
        for (int j = 0; j < n; j++) {
            int k = contacts[j];
            int l = levelOf(set, k);
            level[j] = l;
            levels = Math.max(levels, l);
        }
        // a counting sort by level, stable: counts, then each level's start, then each level's end
        Arrays.fill(levelStart, 0, levels + 1, 0);
        for (int j = 0; j < n; j++) {
            levelStart[level[j]]++;
        }
        int start = 0;
        for (int l = 1; l <= levels; l++) {
            int count = levelStart[l];
            levelStart[l] = start;
            start += count;
        }
        for (int j = 0; j < n; j++) {
            order[levelStart[level[j]]++] = contacts[j];
        }
        pairWithinLevels(set, n, levels);
    }

    /** One more than the highest level among the earlier contacts that contact {@code k} must follow; records its own. */
    private int levelOf(ContactSet set, int k) {
        int a = set.slotA[k];
        int b = set.slotB[k];
        boolean writesA = set.movesA[k];
        boolean writesB = set.movesB[k];
        int after = Math.max(writtenAt[a], writtenAt[b]);
        if (writesA) {
            after = Math.max(after, readAt[a]);
        }
        if (writesB) {
            after = Math.max(after, readAt[b]);
        }
        int l = after + 1;
        readAt[a] = Math.max(readAt[a], l);
        readAt[b] = Math.max(readAt[b], l);
        if (writesA) {
            writtenAt[a] = l;
        }
        if (writesB) {
            writtenAt[b] = l;
        }
        return l;
    }

    /**
     * Reorders each level so that contacts with the same point count come in twos, the first of
     * each two marked; a level's odd ones out follow its pairs.
     */
    private void pairWithinLevels(ContactSet set, int n, int levels) {
        int[] scheduled = level;
        System.arraycopy(order, 0, scheduled, 0, n);
        int out = 0;
        int from = 0;
        for (int l = 1; l <= levels; l++) {
            int end = levelStart[l];
            Arrays.fill(waiting, -1);
            for (int j = from; j < end; j++) {
                int k = scheduled[j];
                int points = set.pointCount[k];
                int partner = waiting[points];
                if (partner < 0) {
                    waiting[points] = k;
                    continue;
                }
                waiting[points] = -1;
                pairedWithNext[out] = true;
                order[out++] = partner;
                pairedWithNext[out] = false;
                order[out++] = k;
            }
            for (int points = 1; points <= ContactSet.MAX_POINTS; points++) {
                if (waiting[points] >= 0) {
                    pairedWithNext[out] = false;
                    order[out++] = waiting[points];
                }
            }
            from = end;
        }
    }

    private void reserve(int n, int slots) {
        if (order.length < n + 2) {
            int cap = Math.max(n + 2, 2 * order.length);
            order = new int[cap];
            pairedWithNext = new boolean[cap];
            level = new int[cap];
            levelStart = new int[cap + 1];
        }
        if (writtenAt.length < slots) {
            int cap = Math.max(slots, 2 * writtenAt.length);
            writtenAt = new int[cap];
            readAt = new int[cap];
        }
    }
}
