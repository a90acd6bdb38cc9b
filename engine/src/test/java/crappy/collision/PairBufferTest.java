package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

class PairBufferTest {
    /**
     * The bucketed sort must give exactly what sorting every packed pair and dropping repeats gives:
     * dense ids (the bucketed path), sparse ids (the fallback), many repeats, and one body in
     * hundreds of pairs (a bucket too big for insertion sort).
     */
    @Test
    void sortUniqueEqualsAPlainSortWithoutRepeats() {
        Random rnd = new Random(7);
        for (int trial = 0; trial < 400; trial++) {
            int kind = trial % 4;
            int n = rnd.nextInt(600);
            int ids = kind == 1 ? 1_000_000 : 1 + rnd.nextInt(300);
            PairBuffer buffer = new PairBuffer();
            long[] expected = new long[n];
            for (int k = 0; k < n; k++) {
                int a = kind == 3 && rnd.nextBoolean() ? 0 : rnd.nextInt(ids);
                int b = rnd.nextInt(ids + 1);
                if (b == a) {
                    b = a + 1;
                }
                if (kind == 2 && k > 0 && rnd.nextBoolean()) {
                    a = buffer.lowId(rnd.nextInt(k));
                    b = a + 1;
                }
                buffer.add(a, b);
                expected[k] = PairBuffer.pack(Math.min(a, b), Math.max(a, b));
            }
            Arrays.sort(expected);
            long[] unique = Arrays.stream(expected).distinct().toArray();
            buffer.sortUnique();
            long[] actual = new long[buffer.size()];
            for (int i = 0; i < actual.length; i++) {
                actual[i] = buffer.packed(i);
            }
            assertArrayEquals(unique, actual, "trial " + trial);
        }
    }
}
