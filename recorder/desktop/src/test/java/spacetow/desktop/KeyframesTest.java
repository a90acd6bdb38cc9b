package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Rectangle;
import java.util.List;
import java.util.Map;
import java.util.NavigableSet;
import java.util.Random;
import java.util.TreeMap;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

class KeyframesTest {
    /** The keyframes as the viewer listed them before: the branch update, then every multiple of the interval after it up to the length. */
    private static NavigableSet<Long> listed(long start, long every, long length) {
        NavigableSet<Long> keyframes = new TreeSet<>();
        if (start > 0) {
            keyframes.add(start);
        }
        if (every > 0) {
            for (long k = (start / every + 1) * every; k <= length; k += every) {
                keyframes.add(k);
            }
        }
        return keyframes;
    }

    @Test
    void theGridAnswersLikeTheListedKeyframes() {
        Random random = new Random(22);
        for (int run = 0; run < 2000; run++) {
            long length = random.nextInt(3000);
            long every = random.nextInt(5) == 0 ? 0 : 1 + random.nextInt(random.nextBoolean() ? 10 : 700);
            long start = random.nextInt(3) == 0 ? 0 : random.nextInt((int) length + 1);
            NavigableSet<Long> set = listed(start, every, length);
            Keyframes grid = Keyframes.grid(start, every, length);
            String what = "start " + start + ", every " + every + ", length " + length;
            for (int probe = 0; probe < 40; probe++) {
                long at = random.nextInt((int) length + 20) - 10;
                assertEquals(set.floor(at), grid.floor(at), what + ": floor " + at);
                assertEquals(set.higher(at), grid.higher(at), what + ": higher " + at);
                assertEquals(set.lower(at), grid.lower(at), what + ": lower " + at);
                assertEquals(set.contains(at), grid.contains(at), what + ": contains " + at);
            }
            assertEquals(List.copyOf(set), grid.first(-5, Integer.MAX_VALUE), what);
        }
    }

    @Test
    void aKeyframeEveryUpdateOfAHugeTraceIsAnsweredWithoutListingThem() {
        long length = 1L << 40;
        Keyframes grid = Keyframes.grid(0, 1, length);
        assertEquals(length, grid.floor(Long.MAX_VALUE));
        assertEquals(length - 1, grid.lower(length));
        assertEquals(null, grid.higher(length));
        assertEquals(1L, grid.higher(0));
        assertTrue(grid.contains(123_456_789_012L));
        assertFalse(grid.contains(length + 1));
        assertEquals(List.of(5L, 6L, 7L), grid.first(5, 3));
    }

    @Test
    void theTimelineDrawsAtMostOneKeyframeTickPerPixelColumn() {
        Rectangle bar = new Rectangle(10, 0, 300, 8);
        long length = 1L << 40;
        Timeline dense = timeline(length, Keyframes.grid(0, 1, length));
        List<Integer> columns = dense.keyframeColumns(bar);
        assertEquals(300, columns.size(), "a keyframe every update ticks every column once");
        for (int i = 0; i < columns.size(); i++) {
            assertEquals(bar.x + i, columns.get(i));
        }
        Timeline sparse = timeline(1000, Keyframes.grid(0, 250, 1000));
        List<Integer> expected = List.of(250L, 500L, 750L, 1000L).stream()
                .map(k -> bar.x + (int) Math.round((k - 1) / 999.0 * 299)).toList();
        assertEquals(expected, sparse.keyframeColumns(bar), "sparse keyframes each get their own tick");
        assertEquals(List.of(bar.x), timeline(1, Keyframes.grid(0, 1, 1)).keyframeColumns(bar));
        assertEquals(List.of(), timeline(1000, Keyframes.grid(0, 0, 1000)).keyframeColumns(bar));
    }

    @Test
    void listedKeyframesAreThoseOfTheSet() {
        Keyframes listed = Keyframes.of(new TreeSet<>(List.of(3L, 40L, 41L)));
        assertEquals(List.of(3L, 40L, 41L), listed.first(0, 10));
        assertEquals(40L, listed.floor(40));
        assertEquals(3L, listed.lower(40));
        assertFalse(listed.contains(39));
    }

    private static Timeline timeline(long length, Keyframes keyframes) {
        return new Timeline(1, length, 1 / 60.0, new TreeMap<Long, String>(Map.of()), keyframes, "1", false, "");
    }
}
