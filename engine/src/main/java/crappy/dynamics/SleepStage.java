package crappy.dynamics;

import java.util.Arrays;
import java.util.List;

/**
 * The end-of-update sleep stage ({@link SleepSettings}): advances every awake dynamic body's still
 * time, joins bodies into islands through the last iteration's contacts and the connectors, and
 * puts to sleep every island whose every body has been still for the settings' timeToSleep. While
 * no body has been still that long the islands are not built at all (most awake updates of a
 * scene that is still settling).
 *
 * <p>Islands are dynamic bodies only: a static body, or a kinematic one, does not join the bodies
 * resting on it into one island (that would join everything standing on the ground). A kinematic
 * body that moves keeps what it touches, or is connected to, awake.
 *
 * <p>Deterministic: bodies are visited in id order, contacts in pair order, connectors in id order,
 * and an island's representative is its lowest body id, so the islands do not depend on the order
 * joins happen in. The union-find runs over the bodies' {@link Body#index() indexes}, whose order
 * is id order, so that its arrays are bounded by the bodies in the world.
 */
final class SleepStage {
    /** By body index: the index of the body's parent in its island's tree. */
    private int[] parent = new int[16];
    /** By body index: the least still time of the island this body represents. */
    private double[] islandStill = new double[16];

    void update(Dynamics dynamics, ContactSet contacts, SleepSettings settings, double deltaT) {
        dynamics.refreshSleepLists();
        Body[] moving = dynamics.moving;
        int n = dynamics.movingCount;
        if (n == 0) {
            return;
        }
        ensureCapacity(moving[n - 1].index + 1);
        double longestStill = 0.0;
        for (int i = 0; i < n; i++) {
            Body b = moving[i];
            parent[b.index] = b.index;
            islandStill[b.index] = Double.POSITIVE_INFINITY;
            if (b.type() == BodyType.DYNAMIC) {
                b.stillTime = settings.still(b.vx, b.vy, b.w) ? b.stillTime + deltaT : 0.0;
                longestStill = islands(b) ? Math.max(longestStill, b.stillTime) : longestStill;
            }
        }
        // An island is as still as its least still body, so while no body has been still long
        // enough no island can be: only the resets by moving kinematic bodies remain to be done.
        boolean anyMaySleep = longestStill >= settings.timeToSleep();
        for (int k = 0; k < contacts.count; k++) {
            join(contacts.bodyA[k], contacts.bodyB[k], anyMaySleep);
        }
        List<Connector> connectors = dynamics.connectors();
        for (int k = 0, m = connectors.size(); k < m; k++) {
            join(connectors.get(k).bodyA(), connectors.get(k).bodyB(), anyMaySleep);
        }
        List<Joint> joints = dynamics.joints().joints();
        for (int k = 0, m = joints.size(); k < m; k++) {
            join(joints.get(k).bodyA(), joints.get(k).bodyB(), anyMaySleep);
        }
        if (!anyMaySleep) {
            return;
        }
        for (int i = 0; i < n; i++) {
            Body b = moving[i];
            if (islands(b)) {
                int root = find(b.index);
                islandStill[root] = Math.min(islandStill[root], b.stillTime);
            }
        }
        for (int i = 0; i < n; i++) {
            Body b = moving[i];
            if (islands(b) && islandStill[find(b.index)] >= settings.timeToSleep()) {
                b.fallAsleep();
            }
        }
    }

    /** Awake dynamic bodies in the world are the ones islands are made of. */
    private static boolean islands(Body b) {
        return b.type() == BodyType.DYNAMIC && b.inWorld && !b.asleep;
    }

    /** A kinematic body with any velocity: it disturbs what it touches. */
    private static boolean drives(Body b) {
        return b.type() == BodyType.KINEMATIC && b.inWorld && (b.vx != 0.0 || b.vy != 0.0 || b.w != 0.0);
    }

    /**
     * Joins the islands of {@code a} and {@code b} when {@code unite} (some island may fall asleep
     * this update), or resets the still time of an island body that a moving kinematic body touches.
     */
    private void join(Body a, Body b, boolean unite) {
        boolean islandA = islands(a);
        boolean islandB = islands(b);
        if (islandA && islandB) {
            if (unite) {
                union(a.index, b.index);
            }
        } else if (islandA && drives(b)) {
            a.stillTime = 0.0;
        } else if (islandB && drives(a)) {
            b.stillTime = 0.0;
        }
    }

    private int find(int index) {
        int root = index;
        while (parent[root] != root) {
            root = parent[root];
        }
        int at = index;
        while (parent[at] != root) {
            int next = parent[at];
            parent[at] = root;
            at = next;
        }
        return root;
    }

    /** Joins two islands under the lower of their representatives. */
    private void union(int x, int y) {
        int rx = find(x);
        int ry = find(y);
        if (rx < ry) {
            parent[ry] = rx;
        } else if (ry < rx) {
            parent[rx] = ry;
        }
    }

    /** How many bodies the per-body arrays have room for. */
    int capacity() {
        return parent.length;
    }

    private void ensureCapacity(int size) {
        if (parent.length < size) {
            int cap = Math.max(size, 2 * parent.length);
            parent = Arrays.copyOf(parent, cap);
            islandStill = Arrays.copyOf(islandStill, cap);
        }
    }
}
