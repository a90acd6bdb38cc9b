package crappy.dynamics;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The soft step's schedule is contact order up to swaps of constraints that share no written slot
 * (so Gauss–Seidel gets the same bits), and the pairs it marks share no written slot.
 */
class SoftScheduleTest {
    private static final int SLOTS = 7;
    /** Slot 0 is a body the solver cannot move, as the ground is. */
    private static final int IMMOVABLE = 0;

    @Test
    void aChainKeepsItsOrderAndPairsOnlyIndependentNeighbours() {
        // (1,2) (2,3) (4,5) (3,4): the first two share slot 2, (4,5) is free, (3,4) follows (2,3) and (4,5)
        ContactSet set = contacts(new int[][] {{1, 2, 2}, {2, 3, 2}, {4, 5, 2}, {3, 4, 2}});
        SoftSchedule schedule = new SoftSchedule();
        schedule.build(set, identity(4), 4, SLOTS);
        assertArrayEquals(new int[] {0, 2, 1, 3}, java.util.Arrays.copyOf(schedule.order, 4));
        assertTrue(schedule.pairedWithNext[0], "(1,2) and (4,5) share nothing");
        assertFalse(schedule.pairedWithNext[1]);
        assertFalse(schedule.pairedWithNext[2]);
        assertFalse(schedule.pairedWithNext[3]);
    }

    @Test
    void contactsOnTheSameImmovableBodyAreIndependent() {
        ContactSet set = contacts(new int[][] {{IMMOVABLE, 1, 1}, {IMMOVABLE, 2, 1}, {IMMOVABLE, 3, 2}});
        SoftSchedule schedule = new SoftSchedule();
        schedule.build(set, identity(3), 3, SLOTS);
        assertTrue(schedule.pairedWithNext[0], "both only read the immovable body");
        assertFalse(schedule.pairedWithNext[1]);
        assertFalse(schedule.pairedWithNext[2], "no partner with two points");
    }

    @Test
    void randomContactSetsAreScheduledEquivalentlyToContactOrder() {
        Random random = new Random(23);
        SoftSchedule schedule = new SoftSchedule();
        for (int trial = 0; trial < 200; trial++) {
            int n = 1 + random.nextInt(16);
            int[][] pairs = new int[n][];
            for (int k = 0; k < n; k++) {
                int a = random.nextInt(SLOTS);
                int b = (a + 1 + random.nextInt(SLOTS - 1)) % SLOTS;
                pairs[k] = new int[] {a, b, 1 + random.nextInt(2)};
            }
            ContactSet set = contacts(pairs);
            schedule.build(set, identity(n), n, SLOTS);
            int[] place = new int[n];
            java.util.Arrays.fill(place, -1);
            for (int j = 0; j < n; j++) {
                int k = schedule.order[j];
                assertEquals(-1, place[k], "each contact once");
                place[k] = j;
            }
            for (int i = 0; i < n; i++) {
                for (int k = i + 1; k < n; k++) {
                    if (conflict(set, i, k)) {
                        assertTrue(place[i] < place[k], "contact " + i + " before " + k + " in trial " + trial);
                    }
                }
            }
            for (int j = 0; j + 1 < n; j++) {
                if (schedule.pairedWithNext[j]) {
                    int first = schedule.order[j];
                    int second = schedule.order[j + 1];
                    assertFalse(conflict(set, first, second), "paired contacts share a written slot");
                    assertEquals(set.pointCount[first], set.pointCount[second]);
                    assertFalse(schedule.pairedWithNext[j + 1], "pairs do not overlap");
                }
            }
        }
    }

    /** Contacts {slotA, slotB, points}; every slot but {@link #IMMOVABLE} movable. */
    private static ContactSet contacts(int[][] pairs) {
        ContactSet set = new ContactSet();
        set.count = pairs.length;
        for (int k = 0; k < pairs.length; k++) {
            set.slotA[k] = pairs[k][0];
            set.slotB[k] = pairs[k][1];
            set.movesA[k] = pairs[k][0] != IMMOVABLE;
            set.movesB[k] = pairs[k][1] != IMMOVABLE;
            set.pointCount[k] = pairs[k][2];
        }
        return set;
    }

    private static boolean conflict(ContactSet set, int i, int k) {
        return shares(set.slotA[i], set.movesA[i], set, k) || shares(set.slotB[i], set.movesB[i], set, k);
    }

    /** Whether {@code slot} (written by its contact if {@code written}) is one contact {@code k} reads and one of the two writes. */
    private static boolean shares(int slot, boolean written, ContactSet set, int k) {
        return (slot == set.slotA[k] && (written || set.movesA[k])) || (slot == set.slotB[k] && (written || set.movesB[k]));
    }

    private static int[] identity(int n) {
        int[] order = new int[n];
        for (int k = 0; k < n; k++) {
            order[k] = k;
        }
        return order;
    }
}
