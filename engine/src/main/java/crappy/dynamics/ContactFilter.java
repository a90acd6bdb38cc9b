package crappy.dynamics;

/**
 * Which candidate pairs become contacts (collision layers; docs/collision.md). Two bodies may
 * touch when each one's can-collide mask accepts the other's tags (a negative mask accepts
 * anything; otherwise at least one tag bit must be shared), neither is in the other's cannot-collide
 * set (connectors with collisions disabled), and at least one is not static. Intangible and frozen
 * bodies pass the filter: they are detected and reported; the solver treats them specially.
 */
final class ContactFilter {
    private ContactFilter() {
    }

    static boolean mayTouch(Body a, Body b) {
        if (a.type() == BodyType.STATIC && b.type() == BodyType.STATIC) {
            return false;
        }
        return accepts(a, b) && accepts(b, a) && !a.cannotCollideWith(b) && !b.cannotCollideWith(a);
    }

    /** True when {@code self}'s mask admits {@code other}'s tags. */
    static boolean accepts(Body self, Body other) {
        int mask = self.canCollideWith();
        return mask < 0 || (mask & other.tags()) != 0;
    }
}
