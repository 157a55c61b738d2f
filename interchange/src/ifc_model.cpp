// The one translation unit that includes IFC++ and Carve (their headers put names such as
// shared_ptr, vec3 and every Ifc* class in the global namespace, and the geometry converter is
// header-only and slow to compile): it reads a model and hands it back as ifc::Model.
#include "ifc_model.hpp"

#include <ifcpp/IFC4/include/IfcBuildingStorey.h>
#include <ifcpp/IFC4/include/IfcElement.h>
#include <ifcpp/IFC4/include/IfcElementQuantity.h>
#include <ifcpp/IFC4/include/IfcFeatureElementSubtraction.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcMassMeasure.h>
#include <ifcpp/IFC4/include/IfcMaterial.h>
#include <ifcpp/IFC4/include/IfcMaterialConstituent.h>
#include <ifcpp/IFC4/include/IfcMaterialConstituentSet.h>
#include <ifcpp/IFC4/include/IfcMaterialLayer.h>
#include <ifcpp/IFC4/include/IfcMaterialLayerSet.h>
#include <ifcpp/IFC4/include/IfcMaterialLayerSetUsage.h>
#include <ifcpp/IFC4/include/IfcMaterialList.h>
#include <ifcpp/IFC4/include/IfcMaterialProfile.h>
#include <ifcpp/IFC4/include/IfcMaterialProfileSet.h>
#include <ifcpp/IFC4/include/IfcMaterialProfileSetUsage.h>
#include <ifcpp/IFC4/include/IfcProject.h>
#include <ifcpp/IFC4/include/IfcQuantityVolume.h>
#include <ifcpp/IFC4/include/IfcQuantityWeight.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcRelAssociatesMaterial.h>
#include <ifcpp/IFC4/include/IfcRelContainedInSpatialStructure.h>
#include <ifcpp/IFC4/include/IfcRelDefinesByProperties.h>
#include <ifcpp/IFC4/include/IfcRelDefinesByType.h>
#include <ifcpp/IFC4/include/IfcTypeObject.h>
#include <ifcpp/IFC4/include/IfcVolumeMeasure.h>
#include <ifcpp/geometry/Carve/GeometryConverter.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/model/UnitConverter.h>
#include <ifcpp/reader/ReaderSTEP.h>

#include <map>
#include <unordered_map>

namespace rubicon::interchange::ifc {

namespace {

// IFC++ gives text as wide strings (UTF-32 here, the reader having decoded STEP's \X2\ escapes).
std::string utf8(const std::wstring& wide) {
    std::string out;
    for (const wchar_t wc : wide) {
        const auto c = static_cast<std::uint32_t>(wc);
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x110000) {
            out += static_cast<char>(0xF0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

template <class Label>
std::string text(const shared_ptr<Label>& label) {
    return label ? utf8(label->m_value) : std::string();
}

// Where IFC++'s messages go: its StatusCallback drops them unless both a function and a non-null
// object are set, so the object is the model being filled.
void collectMessage(void* target, shared_ptr<StatusCallback::Message> message) {
    if (!message || target == nullptr) return;
    auto& model = *static_cast<Model*>(target);
    const int id = message->m_entity != nullptr ? message->m_entity->m_entity_id : 0;
    if (message->m_message_type == StatusCallback::MESSAGE_TYPE_ERROR)
        (model.tessellating ? model.geometryErrors : model.errors).push_back({id, utf8(message->m_message_text)});
    else if (message->m_message_type == StatusCallback::MESSAGE_TYPE_WARNING) model.warnings.push_back({id, utf8(message->m_message_text)});
}

void addMaterial(const shared_ptr<IfcMaterial>& material, std::vector<std::string>& names) {
    if (material && material->m_Name) names.push_back(text(material->m_Name));
}

// The materials a definition (an occurrence or its type) is associated with, in every form IFC2x3
// and IFC4 write them.
void materialsOf(const IfcObjectDefinition& object, std::vector<std::string>& names) {
    for (const auto& weak : object.m_HasAssociations_inverse) {
        const auto association = dynamic_pointer_cast<IfcRelAssociatesMaterial>(weak.lock());
        if (!association || !association->m_RelatingMaterial) continue;
        const auto& select = association->m_RelatingMaterial;
        if (auto m = dynamic_pointer_cast<IfcMaterial>(select)) {
            addMaterial(m, names);
        } else if (auto usage = dynamic_pointer_cast<IfcMaterialLayerSetUsage>(select)) {
            if (usage->m_ForLayerSet)
                for (const auto& layer : usage->m_ForLayerSet->m_MaterialLayers)
                    if (layer) addMaterial(layer->m_Material, names);
        } else if (auto layers = dynamic_pointer_cast<IfcMaterialLayerSet>(select)) {
            for (const auto& layer : layers->m_MaterialLayers)
                if (layer) addMaterial(layer->m_Material, names);
        } else if (auto list = dynamic_pointer_cast<IfcMaterialList>(select)) {
            for (const auto& m2 : list->m_Materials) addMaterial(m2, names);
        } else if (auto profileUsage = dynamic_pointer_cast<IfcMaterialProfileSetUsage>(select)) {
            if (profileUsage->m_ForProfileSet)
                for (const auto& profile : profileUsage->m_ForProfileSet->m_MaterialProfiles)
                    if (profile) addMaterial(profile->m_Material, names);
        } else if (auto profiles = dynamic_pointer_cast<IfcMaterialProfileSet>(select)) {
            for (const auto& profile : profiles->m_MaterialProfiles)
                if (profile) addMaterial(profile->m_Material, names);
        } else if (auto constituents = dynamic_pointer_cast<IfcMaterialConstituentSet>(select)) {
            for (const auto& constituent : constituents->m_MaterialConstituents)
                if (constituent) addMaterial(constituent->m_Material, names);
        }
    }
}

void quantitiesOf(const IfcObject& object, Element& element) {
    for (const auto& weak : object.m_IsDefinedBy_inverse) {
        const auto relation = weak.lock();
        if (!relation) continue;
        const auto quantities = dynamic_pointer_cast<IfcElementQuantity>(relation->m_RelatingPropertyDefinition);
        if (!quantities) continue;
        for (const auto& quantity : quantities->m_Quantities) {
            if (auto volume = dynamic_pointer_cast<IfcQuantityVolume>(quantity); volume && volume->m_VolumeValue)
                element.volumes.emplace_back(text(volume->m_Name), volume->m_VolumeValue->m_value);
            else if (auto weight = dynamic_pointer_cast<IfcQuantityWeight>(quantity); weight && weight->m_WeightValue && !element.weight)
                element.weight = weight->m_WeightValue->m_value;
        }
    }
}

int storeyOf(const IfcElement& element) {
    for (const auto& weak : element.m_ContainedInStructure_inverse)
        if (auto relation = weak.lock())
            if (auto storey = dynamic_pointer_cast<IfcBuildingStorey>(relation->m_RelatingStructure)) return storey->m_entity_id;
    return 0;
}

int aggregateOf(const IfcElement& element) {
    for (const auto& weak : element.m_Decomposes_inverse)
        if (auto relation = weak.lock())
            if (auto parent = dynamic_pointer_cast<IfcElement>(relation->m_RelatingObject)) return parent->m_entity_id;
    return 0;
}

// The closed solids of a product's body representations, in the site frame.
void bodyOf(ProductShapeData& shape, Element& element) {
    const carve::math::Matrix transform = shape.getTransform();
    for (const auto& representation : shape.m_vec_representations) {
        if (!representation) continue;
        const std::wstring& identifier = representation->m_representation_identifier;
        if (!identifier.empty() && identifier != L"Body") continue;
        for (const auto& item : representation->m_vec_item_data) {
            if (!item) continue;
            if (!item->m_meshsets_open.empty()) element.openSurfaces = true;
            for (auto& meshset : item->m_meshsets) {
                if (!meshset) continue;
                CSG_Adapter::retriangulateMeshSet(meshset);
                std::unordered_map<const void*, std::uint32_t> index;
                for (const auto* mesh : meshset->meshes) {
                    if (!mesh->isClosed()) element.openSurfaces = true;
                    for (const auto* face : mesh->faces) {
                        std::vector<std::uint32_t> corners;
                        const auto* edge = face->edge;
                        for (std::size_t k = 0; k < face->n_edges; ++k, edge = edge->next) {
                            auto [at, added] = index.try_emplace(edge->vert, static_cast<std::uint32_t>(element.body.vertices.size()));
                            if (added) {
                                const carve::geom::vector<3> v = transform * edge->vert->v;
                                element.body.vertices.push_back({v.x, v.y, v.z});
                            }
                            corners.push_back(at->second);
                        }
                        for (std::size_t k = 1; k + 1 < corners.size(); ++k)
                            element.body.triangles.push_back({corners[0], corners[k], corners[k + 1]});
                    }
                }
            }
        }
    }
}

}  // namespace

Model readModel(std::string content) {
    Model result;
    auto model = std::make_shared<BuildingModel>();
    auto reader = std::make_shared<ReaderSTEP>();
    reader->setMessageCallBack(&result, &collectMessage);
    model->setMessageCallBack(&result, &collectMessage);
    // Not loadModelFromFile: on Linux it fails to set a Windows locale and loads nothing.
    reader->loadModelFromString(content, model);
    result.metresPerUnit = model->getUnitConverter()->getLengthInMeterFactor();

    const auto& entities = model->getMapIfcEntities();
    result.entities = entities.size();
    std::vector<shared_ptr<IfcElement>> elements;
    for (const auto& [id, entity] : entities) {
        if (!entity) continue;
        if (dynamic_pointer_cast<IfcProject>(entity)) result.hasProject = true;
        if (auto storey = dynamic_pointer_cast<IfcBuildingStorey>(entity)) {
            const double elevation = storey->m_Elevation ? storey->m_Elevation->m_value * result.metresPerUnit : 0.0;
            result.storeys.push_back({id, text(storey->m_Name), elevation});
        }
        auto element = dynamic_pointer_cast<IfcElement>(entity);
        if (element && !dynamic_pointer_cast<IfcFeatureElementSubtraction>(element)) elements.push_back(element);
    }
    if (elements.empty()) return result;

    auto converter = std::make_shared<GeometryConverter>(model);
    converter->setMessageCallBack(&result, &collectMessage);
    converter->getGeomSettings()->setNumVerticesPerCircle(16);
    result.tessellating = true;
    try {
        converter->convertGeometry();
    } catch (const std::exception& e) {
        result.geometryErrors.push_back({0, e.what()});
    } catch (const carve::exception& e) {
        result.geometryErrors.push_back({0, e.str()});
    }
    const auto& shapes = converter->getShapeInputData();

    for (const auto& ifcElement : elements) {
        Element element;
        element.stepId = ifcElement->m_entity_id;
        element.globalId = ifcElement->m_GlobalId ? utf8(ifcElement->m_GlobalId->m_value) : std::string();
        element.name = text(ifcElement->m_Name);
        element.entity = ifcElement->className();
        element.storey = storeyOf(*ifcElement);
        element.aggregate = aggregateOf(*ifcElement);
        materialsOf(*ifcElement, element.materials);
        if (element.materials.empty())
            for (const auto& weak : ifcElement->m_IsTypedBy_inverse)
                if (auto typing = weak.lock(); typing && typing->m_RelatingType) materialsOf(*typing->m_RelatingType, element.materials);
        quantitiesOf(*ifcElement, element);
        if (auto shape = shapes.find(element.stepId); shape != shapes.end() && shape->second) bodyOf(*shape->second, element);
        result.elements.push_back(std::move(element));
    }
    return result;
}

}  // namespace rubicon::interchange::ifc
