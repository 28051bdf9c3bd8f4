#include "ompl_semantic/environment/Mesh.h"

#include <array>
#include <functional>
#include <stdexcept>
#include <sys/stat.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic
{
    namespace
    {
        /** Refuses a path that is not a non-empty regular file within the byte limit, before assimp reads it. */
        void checkMeshFile(const std::string &path, const MeshLimits &limits)
        {
            struct stat st;
            if (stat(path.c_str(), &st) != 0)
                throw InputError({path}, "mesh file does not exist");
            if (S_ISDIR(st.st_mode))
                throw InputError({path}, "mesh path is a directory, not a file");
            if (!S_ISREG(st.st_mode))
                throw InputError({path}, "mesh path is not a regular file");
            if (st.st_size == 0)
                throw InputError({path}, "mesh file is empty");
            if (static_cast<std::size_t>(st.st_size) > limits.maxBytes)
                throw InputError({path}, "mesh file has " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                                             std::to_string(limits.maxBytes) +
                                             " (raise it with the scene key 'limits: {mesh_bytes: N}')");
        }

        /** Counts the triangles of a scene read without post-processing (a polygon of k vertices: k - 2), per
            node reference (an instanced mesh costs its triangles once per instance), and refuses a scene over
            the limit or without triangles. The count stops once it is over the limit. */
        void checkTriangleCount(const aiScene *raw, const std::string &path, const MeshLimits &limits)
        {
            std::size_t count = 0;
            std::function<void(const aiNode *, int)> visit = [&](const aiNode *node, int depth) {
                if (depth > 1000)
                    throw InputError({path}, "mesh node hierarchy is deeper than 1000 levels");
                for (unsigned i = 0; i < node->mNumMeshes && count <= limits.maxTriangles; ++i)
                {
                    if (node->mMeshes[i] >= raw->mNumMeshes)
                        throw InputError({path}, "mesh file references a mesh it does not contain");
                    const aiMesh *mesh = raw->mMeshes[node->mMeshes[i]];
                    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                        if (mesh->mFaces[f].mNumIndices >= 3)
                            count += mesh->mFaces[f].mNumIndices - 2;
                }
                for (unsigned c = 0; c < node->mNumChildren && count <= limits.maxTriangles; ++c)
                    visit(node->mChildren[c], depth + 1);
            };
            visit(raw->mRootNode, 0);
            if (count > limits.maxTriangles)
                throw InputError({path}, "mesh has more triangles than the limit of " + std::to_string(limits.maxTriangles) +
                                             " (raise it with the scene key 'limits: {mesh_triangles: N}')");
            if (count == 0)
                throw InputError({path}, "mesh has no triangles (only points or lines?)");
        }

        /** The triangles of every mesh of a triangulated scene, with the node transforms applied and scaled. */
        TriangleMesh collectTriangles(const aiScene *scene, const std::string &path, double scale)
        {
            TriangleMesh out;
            std::function<void(const aiNode *, const aiMatrix4x4 &)> visit = [&](const aiNode *node, const aiMatrix4x4 &parent) {
                const aiMatrix4x4 transform = parent * node->mTransformation;
                for (unsigned i = 0; i < node->mNumMeshes; ++i)
                {
                    const aiMesh *mesh = scene->mMeshes[node->mMeshes[i]];
                    const int offset = static_cast<int>(out.vertices.size());
                    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
                    {
                        const aiVector3D p = transform * mesh->mVertices[v];
                        out.vertices.emplace_back(p.x * scale, p.y * scale, p.z * scale);
                    }
                    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                    {
                        const aiFace &face = mesh->mFaces[f];
                        if (face.mNumIndices != 3)
                            continue;
                        bool inRange = true;
                        for (int k = 0; k < 3; ++k)
                            inRange = inRange && face.mIndices[k] < mesh->mNumVertices;
                        if (!inRange)
                            throw InputError({path}, "mesh face " + std::to_string(f + 1) + " refers to a vertex that does not exist");
                        out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                                                 offset + static_cast<int>(face.mIndices[1]),
                                                 offset + static_cast<int>(face.mIndices[2])});
                    }
                }
                for (unsigned c = 0; c < node->mNumChildren; ++c)
                    visit(node->mChildren[c], transform);
            };
            visit(scene->mRootNode, aiMatrix4x4());
            return out;
        }

        /** Drops the zero-area triangles (repeated or collinear vertices), which carry no surface: a few are
            dropped, more than 10 % mean that the file is broken or in the wrong units. */
        void dropDegenerateTriangles(TriangleMesh &out, const std::string &path)
        {
            std::vector<std::array<int, 3>> kept;
            std::size_t firstBad = 0, bad = 0;
            for (std::size_t t = 0; t < out.triangles.size(); ++t)
            {
                const auto &tri = out.triangles[t];
                const Eigen::Vector3d &a = out.vertices[tri[0]], &b = out.vertices[tri[1]], &c = out.vertices[tri[2]];
                if (!(0.5 * (b - a).cross(c - a).norm() >= 1e-14))
                {
                    if (bad++ == 0)
                        firstBad = t + 1;
                    continue;
                }
                kept.push_back(tri);
            }
            if (bad * 10 > out.triangles.size())
                throw InputError({path}, std::to_string(bad) + " of " + std::to_string(out.triangles.size()) +
                                             " triangles are degenerate (zero area or repeated vertices; the first is "
                                             "triangle " + std::to_string(firstBad) + ")");
            out.triangles.swap(kept);
        }
    }  // namespace

    TriangleMesh loadMeshFile(const std::string &path, double scale, const MeshLimits &limits)
    {
        checkMeshFile(path, limits);
        Assimp::Importer importer;
        importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
        // Read without post-processing first, so that the triangle limit is checked before assimp
        // triangulates and indexes a huge mesh.
        const aiScene *raw = importer.ReadFile(path, 0);
        if (!raw || !raw->mRootNode)
            throw InputError({path}, std::string("assimp cannot read the mesh: ") + importer.GetErrorString());
        checkTriangleCount(raw, path, limits);
        const aiScene *scene =
            importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
        if (!scene || !scene->mRootNode)
            throw InputError({path}, std::string("assimp cannot read the mesh: ") + importer.GetErrorString());
        TriangleMesh out = collectTriangles(scene, path, scale);
        if (out.triangles.empty())
            throw InputError({path}, "mesh has no triangles (only points or lines?)");
        for (std::size_t i = 0; i < out.vertices.size(); ++i)
            if (!out.vertices[i].allFinite())
                throw InputError({path}, "mesh vertex " + std::to_string(i + 1) + " has a NaN or infinite coordinate");
        dropDegenerateTriangles(out, path);
        // assimp keeps per-face vertices of STL files (their normals differ): join them by position.
        out.mergeVertices(1e-9);
        if (out.triangles.empty())
            throw InputError({path}, "every triangle of the mesh is degenerate");
        return out;
    }

    void saveMeshFile(const TriangleMesh &mesh, const std::string &path, const std::string &formatId)
    {
        aiScene scene;
        scene.mRootNode = new aiNode();
        scene.mMaterials = new aiMaterial *[1];
        scene.mMaterials[0] = new aiMaterial();
        scene.mNumMaterials = 1;
        scene.mMeshes = new aiMesh *[1];
        scene.mMeshes[0] = new aiMesh();
        scene.mNumMeshes = 1;
        scene.mMeshes[0]->mMaterialIndex = 0;
        scene.mRootNode->mMeshes = new unsigned int[1];
        scene.mRootNode->mMeshes[0] = 0;
        scene.mRootNode->mNumMeshes = 1;
        aiMesh *m = scene.mMeshes[0];
        m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
        m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
        m->mVertices = new aiVector3D[m->mNumVertices];
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            m->mVertices[i] = aiVector3D(static_cast<float>(mesh.vertices[i].x()), static_cast<float>(mesh.vertices[i].y()),
                                         static_cast<float>(mesh.vertices[i].z()));
        m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
        m->mFaces = new aiFace[m->mNumFaces];
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        {
            m->mFaces[f].mNumIndices = 3;
            m->mFaces[f].mIndices = new unsigned int[3];
            for (int k = 0; k < 3; ++k)
                m->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
        }
        Assimp::Exporter exporter;
        if (exporter.Export(&scene, formatId, path) != AI_SUCCESS)
            throw std::runtime_error(path + ": assimp cannot export: " + exporter.GetErrorString());
    }
}  // namespace ompl_semantic
