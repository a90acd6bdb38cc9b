package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * Shapes from 10⁻³ to 10³ units in one scene (docs/stability.md). Each rests on its face with an
 * overlap of at most 3% of its size: the slop is 0.0005 or 5% of the half-thickness, whichever is
 * smaller, so a resting overlap is at most 2.5% of the side plus what the last position pass leaves.
 */
class SizeExtremesTest {

    @Test
    void bodiesFromAMillimetreToAKilometreRestOnTheirFaces() {
        for (Sizes.Row r : Sizes.run(250)) {
            System.out.println("size " + r);
            assertTrue(r.relativeOverlap() <= 0.03, () -> r.body() + " of size " + r.size() + " overlaps the floor by "
                    + r.relativeOverlap() + " of its size");
            assertTrue(r.relativeOverlap() >= 0, () -> r.body() + " of size " + r.size() + " floats: " + r);
            assertTrue(r.verticalSpeed() <= 1e-9, () -> r.body() + " of size " + r.size() + " still moves: " + r);
            assertTrue(r.tilt() <= 1e-4, () -> r.body() + " of size " + r.size() + " tilts: " + r);
        }
    }
}
