package spacetow.mcap;

import java.util.Arrays;

/** A schema for channel messages: id (1..65535; 0 means "no schema" and is never a record), name, encoding, data. */
public record Schema(int id, String name, String encoding, byte[] data) implements McapRecord {
    public Schema {
        Fields.u16("schema id", id);
        Fields.text("name", name);
        Fields.text("encoding", encoding);
        Fields.bytes("data", data);
    }

    @Override
    public int opcode() {
        return Opcode.SCHEMA;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Schema s && id == s.id && name.equals(s.name) && encoding.equals(s.encoding)
                && Arrays.equals(data, s.data);
    }

    @Override
    public int hashCode() {
        return (id * 31 + name.hashCode()) * 31 + Arrays.hashCode(data);
    }

    @Override
    public String toString() {
        return "Schema[id=" + id + ", name=" + name + ", encoding=" + encoding + ", data=" + data.length + " bytes]";
    }
}
