package spacetow.trace;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * Each body's role ({@link Simulation#role}) as UTF-8 bytes, for the {@code /state} message of
 * every update: asked of the simulation and encoded only when a body is first seen or its tags
 * change, since a role is a function of the body's id and tags (a debris number is given once,
 * on the first ask). Looking a role up every update would build a string per debris body and
 * search a scene's names per body.
 */
final class RoleBytes {
    private int[] tagsById = new int[16];
    private byte[][] bytesById = new byte[16][];

    byte[] of(Simulation simulation, int id, int tags) {
        if (id >= bytesById.length) {
            int capacity = Math.max(id + 1, 2 * bytesById.length);
            tagsById = Arrays.copyOf(tagsById, capacity);
            bytesById = Arrays.copyOf(bytesById, capacity);
        }
        byte[] bytes = bytesById[id];
        if (bytes == null || tagsById[id] != tags) {
            bytes = simulation.role(id, tags).getBytes(StandardCharsets.UTF_8);
            bytesById[id] = bytes;
            tagsById[id] = tags;
        }
        return bytes;
    }
}
