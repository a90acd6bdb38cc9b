package crappy.dynamics;

import java.util.Arrays;

/**
 * The callback stage, after the impulses: {@code collidedWith} on both bodies of every touching
 * contact in pair (id) order, then {@code collidedWithTags} once per body that touched anything,
 * in id order, with the OR of the tags of everything it touched. Reads the contacts; writes
 * nothing of the simulation (what the callbacks do is theirs).
 *
 * <p>Deterministic because contacts are in pair order and the touched ids are sorted before the
 * second round.
 */
final class CallbackDispatch {
    private int[] tagsHitById = new int[16];
    private Body[] hitById = new Body[16];
    private int[] touchedIds = new int[16];

    /** Fires the callbacks of {@code contacts}, whose bodies have ids up to {@code maxBodyId}. */
    void dispatch(ContactSet contacts, int maxBodyId) {
        if (hitById.length <= maxBodyId) {
            int cap = Math.max(maxBodyId + 1, 2 * hitById.length);
            tagsHitById = Arrays.copyOf(tagsHitById, cap);
            hitById = Arrays.copyOf(hitById, cap);
        }
        int touched = 0;
        for (int k = 0; k < contacts.count; k++) {
            if (!contacts.touching[k]) {
                continue;
            }
            Body a = contacts.bodyA[k];
            Body b = contacts.bodyB[k];
            a.callbacks().collidedWith(b.view());
            b.callbacks().collidedWith(a.view());
            touched = markHit(a, b.tags(), touched);
            touched = markHit(b, a.tags(), touched);
        }
        Arrays.sort(touchedIds, 0, touched);
        for (int k = 0; k < touched; k++) {
            int id = touchedIds[k];
            int bits = tagsHitById[id];
            Body body = hitById[id];
            tagsHitById[id] = 0;
            hitById[id] = null;
            body.callbacks().collidedWithTags(bits);
        }
    }

    /** Records that {@code body} touched something tagged {@code tags}; returns the new touched count. */
    private int markHit(Body body, int tags, int touched) {
        int id = body.id();
        tagsHitById[id] |= tags;
        if (hitById[id] != null) {
            return touched;
        }
        hitById[id] = body;
        if (touched == touchedIds.length) {
            touchedIds = Arrays.copyOf(touchedIds, touched * 2);
        }
        touchedIds[touched] = id;
        return touched + 1;
    }
}
