package crappy.dynamics;

import java.util.Arrays;

/**
 * The callback stage, after the impulses: {@code collidedWith} on both bodies of every touching
 * contact in pair (id) order, then {@code collidedWithTags} once per body that touched anything,
 * in id order, with the OR of the tags of everything it touched. Reads the contacts; writes
 * nothing of the simulation (what the callbacks do is theirs).
 *
 * <p>Deterministic because contacts are in pair order and the second round walks the touched ids
 * in ascending order, read off a bit set of them (one bit per id), which also keeps the stage free
 * of allocation: a general sort of the ids would allocate its run buffers on large inputs.
 */
final class CallbackDispatch {
    private int[] tagsHitById = new int[16];
    private Body[] hitById = new Body[16];
    /** Bit {@code id} of word {@code id / 64} is set while body {@code id} has touched something this round. */
    private long[] touchedBits = new long[1];

    /** Fires the callbacks of {@code contacts}, whose bodies have ids up to {@code maxBodyId}. */
    void dispatch(ContactSet contacts, int maxBodyId) {
        if (hitById.length <= maxBodyId) {
            int cap = Math.max(maxBodyId + 1, 2 * hitById.length);
            tagsHitById = Arrays.copyOf(tagsHitById, cap);
            hitById = Arrays.copyOf(hitById, cap);
            touchedBits = Arrays.copyOf(touchedBits, (cap + 63) >>> 6);
        }
        boolean touched = false;
        for (int k = 0; k < contacts.count; k++) {
            if (!contacts.touching[k]) {
                continue;
            }
            Body a = contacts.bodyA[k];
            Body b = contacts.bodyB[k];
            a.callbacks().collidedWith(b.view());
            b.callbacks().collidedWith(a.view());
            markHit(a, b.tags());
            markHit(b, a.tags());
            touched = true;
        }
        if (touched) {
            dispatchTags(maxBodyId);
        }
    }

    /** Records that {@code body} touched something tagged {@code tags}. */
    private void markHit(Body body, int tags) {
        int id = body.id();
        tagsHitById[id] |= tags;
        hitById[id] = body;
        touchedBits[id >>> 6] |= 1L << id;
    }

    /** The second round: {@code collidedWithTags} per touched body in ascending id order, clearing the marks. */
    private void dispatchTags(int maxBodyId) {
        for (int word = 0, words = (maxBodyId >>> 6) + 1; word < words; word++) {
            long bits = touchedBits[word];
            touchedBits[word] = 0L;
            while (bits != 0L) {
                int id = (word << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                int tags = tagsHitById[id];
                Body body = hitById[id];
                tagsHitById[id] = 0;
                hitById[id] = null;
                body.callbacks().collidedWithTags(tags);
            }
        }
    }
}
