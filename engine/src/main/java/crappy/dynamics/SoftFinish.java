package crappy.dynamics;

/**
 * The end of the soft step's contact solve ({@link ContactSolver#solveSoft}): one sweep over the
 * contacts in contact order that reads each solvable contact's impulses from its packed
 * constraint, writes them back to the {@link ContactSet}, sets the sliding and touching flags and
 * makes the warm-start store, where the other solver makes three sweeps (flags, store, and no
 * write-back, since it solves in the set).
 */
final class SoftFinish {
    private SoftFinish() {
    }

    /**
     * After the soft step's last sub-step, one sweep in contact order: each solvable contact's
     * impulses read from its constraint and written back to the {@link ContactSet} (for the
     * readout), every contact's sliding and touching flags ({@link ContactSolver#finish}'s), and the warm-start
     * cache replaced by the points' impulses and anchors ({@link WarmStartCache#store}'s entries,
     * in its order).
     */
    static void finish(ContactSet set, SoftConstraints constraints, WarmStartCache cache) {
        cache.beginStore(set);
        for (int k = 0; k < set.count; k++) {
            int j = constraints.constraintOf(k);
            if (j >= 0) {
                finishSolved(set, k, constraints, j, cache);
            } else {
                ContactSolver.finish(set, k);
                storePoints(set, k, cache);
            }
        }
        cache.endStore();
    }

    /** {@link #finish} for solvable contact {@code k}, solved as constraint {@code j}. */
    private static void finishSolved(ContactSet set, int k, SoftConstraints constraints, int j,
            WarmStartCache cache) {
        double[] d = set.data;
        double[] packed = constraints.data;
        int at = constraints.offset(j) + SoftConstraints.HEADER;
        double friction = d[k * ContactSet.STRIDE + ContactSet.FRICTION];
        boolean touching = false;
        for (int i = 0; i < set.pointCount[k]; i++) {
            int from = at + i * SoftConstraints.POINT;
            int to = ContactSet.point(k, i);
            int q = k * ContactSet.MAX_POINTS + i;
            double normal = packed[from + SoftConstraints.NORMAL_IMPULSE];
            double tangent = packed[from + SoftConstraints.TANGENT_IMPULSE];
            double most = packed[from + SoftConstraints.MAX_NORMAL_IMPULSE];
            d[to + ContactSet.NORMAL_IMPULSE] = normal;
            d[to + ContactSet.MAX_NORMAL_IMPULSE] = most;
            d[to + ContactSet.TANGENT_IMPULSE] = tangent;
            set.sliding[q] = ContactSolver.slides(normal, tangent, friction);
            touching |= d[to + ContactSet.SEPARATION] <= 0.0 || most > 0.0;
            // a solvable contact is never a sensor's, so all its points are cached
            cache.add(set, k, i, normal, tangent);
        }
        set.touching[k] = touching;
    }

    /** Contact {@code k}'s points into the warm-start store being made, unless it is a sensor's. */
    private static void storePoints(ContactSet set, int k, WarmStartCache cache) {
        if (set.sensorOnly[k]) {
            return;
        }
        for (int i = 0; i < set.pointCount[k]; i++) {
            int p = ContactSet.point(k, i);
            cache.add(set, k, i, set.data[p + ContactSet.NORMAL_IMPULSE], set.data[p + ContactSet.TANGENT_IMPULSE]);
        }
    }
}
