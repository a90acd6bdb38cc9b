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
        return mayTouch(a.type() == BodyType.STATIC, a.tags(), a.canCollideWith(), b.type() == BodyType.STATIC,
                b.tags(), b.canCollideWith()) && !a.cannotCollideWith(b) && !b.cannotCollideWith(a);
    }

    /** The filter without the cannot-collide sets: neither static, and each mask admits the other's tags. */
    static boolean mayTouch(boolean staticA, int tagsA, int maskA, boolean staticB, int tagsB, int maskB) {
        return !(staticA && staticB) && accepts(maskA, tagsB) && accepts(maskB, tagsA);
    }

    /** True when {@code mask} admits {@code tags}. */
    private static boolean accepts(int mask, int tags) {
        return mask < 0 || (mask & tags) != 0;
    }
}
