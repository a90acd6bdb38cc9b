package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.Transform;
import crappy.math.Vec2;
import org.junit.jupiter.api.Test;

class SmoothEndsTest {
    private static int[] flags(double[]... edges) {
        int n = edges.length;
        double[] sx = new double[n];
        double[] sy = new double[n];
        double[] ex = new double[n];
        double[] ey = new double[n];
        for (int i = 0; i < n; i++) {
            sx[i] = edges[i][0];
            sy[i] = edges[i][1];
            ex[i] = edges[i][2];
            ey[i] = edges[i][3];
        }
        return SmoothEnds.of(sx, sy, ex, ey);
    }

    @Test
    void flatAndValleyJointsAreSmoothRidgesAreNot() {
        int s = SmoothEnds.START;
        int e = SmoothEnds.END;
        // flat floor of two edges
        assertArrayEquals(new int[] {e, s}, flags(new double[] {0, 0, 1, 0}, new double[] {1, 0, 2, 0}));
        // floor then a rising slope: a valley
        assertArrayEquals(new int[] {e, s}, flags(new double[] {0, 0, 1, 0}, new double[] {1, 0, 2, 1}));
        // floor then a falling slope: a ridge keeps its end circles
        assertArrayEquals(new int[] {0, 0}, flags(new double[] {0, 0, 1, 0}, new double[] {1, 0, 2, -1}));
        // opposite windings face opposite ways: not joined
        assertArrayEquals(new int[] {0, 0}, flags(new double[] {0, 0, 1, 0}, new double[] {2, 0, 1, 0}));
        // a closed square drawn clockwise faces outwards (a block): every corner is a ridge
        assertArrayEquals(new int[] {0, 0, 0, 0}, flags(new double[] {0, 0, 0, 1}, new double[] {0, 1, 1, 1},
                new double[] {1, 1, 1, 0}, new double[] {1, 0, 0, 0}));
        // drawn anticlockwise it faces inwards (a room): every corner is a valley
        int[] room = flags(new double[] {0, 0, 1, 0}, new double[] {1, 0, 1, 1}, new double[] {1, 1, 0, 1},
                new double[] {0, 1, 0, 0});
        assertArrayEquals(new int[] {s | e, s | e, s | e, s | e}, room);
    }

    @Test
    void endpointsThatDifferByRoundingStillJoin() {
        assertArrayEquals(new int[] {SmoothEnds.END, SmoothEnds.START},
                flags(new double[] {0, 0, 0.1 + 0.2, 0}, new double[] {0.3, 0, 1, 0}));
    }

    @Test
    void noEndContactAtASmoothEnd() {
        NarrowPhase narrow = new NarrowPhase();
        Manifold m = new Manifold();
        Pose identity = new Pose().set(Transform.IDENTITY);
        EdgeShape next = new EdgeShape(new Vec2(0, 0), new Vec2(1, 0), 0.2);
        // a box on the previous edge, its leading face just short of this edge's start
        Pose box = new Pose().set(Transform.of(-0.3001, 0.1995, 0));
        narrow.collide(next, identity, 0, PolygonShape.box(0.3, 0.2), box, 0, 0.01, m);
        assertEquals(1, m.pointCount(), "an isolated edge's start is a round end that the face meets");
        assertEquals(-1.0, m.normalX(), 1e-12);
        narrow.collide(next, identity, SmoothEnds.START, PolygonShape.box(0.3, 0.2), box, 0, 0.01, m);
        assertEquals(0, m.pointCount(), "at a smooth start the neighbour's face holds the box");
        // a circle centred exactly over the seam still gets the face contact
        narrow.collide(next, identity, SmoothEnds.START, CircleShape.of(0.2), new Pose().set(Transform.of(0, 0.19, 0)),
                0, 0.0, m);
        assertEquals(1, m.pointCount());
        assertEquals(1.0, m.normalY(), 1e-12);
        assertEquals(-0.01, m.separation(0), 1e-12);
    }
}
